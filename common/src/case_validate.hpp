#pragma once
#include "case_reader.hpp"
#include "dembench/case.hpp"

namespace dembench::detail {
// Cross-field and physical checks, run after every key has parsed cleanly.
void validate_case(const Case& c, ParseContext& ctx);
}  // namespace dembench::detail
