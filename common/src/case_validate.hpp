#pragma once
#include "case_reader.hpp"
#include "dembench/case.hpp"

namespace dembench::detail {
// Cross-field and physical checks, run after every key has parsed cleanly.
void validate_case(const Case& c, ParseContext& ctx);
// A name (name_problem) or free text (no control characters, at most
// kMaxTextLength bytes) read from `key` at `line`; a problem becomes an issue.
inline constexpr std::size_t kMaxTextLength = 1000;
void check_name(ParseContext& ctx, int line, const std::string& key, const std::string& value);
void check_text(ParseContext& ctx, int line, const std::string& key, const std::string& value);
}  // namespace dembench::detail
