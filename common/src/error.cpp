#include "dembench/error.hpp"

#include <fmt/format.h>

namespace dembench {

std::string CaseIssue::format() const {
  std::string where = file;
  if (line > 0) where += fmt::format(":{}", line);
  if (key.empty()) return fmt::format("{}: {}", where, message);
  return fmt::format("{}: key '{}': {}", where, key, message);
}

namespace {
std::string join_issues(const std::vector<CaseIssue>& issues) {
  std::string out;
  for (const auto& i : issues) {
    if (!out.empty()) out += '\n';
    out += i.format();
  }
  return out;
}
}  // namespace

CaseError::CaseError(std::vector<CaseIssue> issues)
    : Error(join_issues(issues)), issues_(std::move(issues)) {}

EngineError::EngineError(const std::string& message, std::string log_path,
                         std::string log_tail)
    : Error(log_path.empty() ? message
                             : fmt::format("{} The log is {}; its last lines:\n{}", message,
                                           log_path, log_tail)),
      log_path_(std::move(log_path)),
      log_tail_(std::move(log_tail)) {}

}  // namespace dembench
