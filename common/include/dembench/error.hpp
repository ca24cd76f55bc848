#pragma once
// The suite's one error hierarchy. Library code throws; only app/main.cpp
// turns an Error into an exit status. Messages are full sentences that name
// the file, key or dataset involved, so a user can act on them directly.
#include <stdexcept>
#include <string>
#include <vector>

namespace dembench {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A problem in a case or campaign file. Carries every problem found, not just
// the first, so `check-case` can list them all.
struct CaseIssue {
  std::string file;
  int line = 0;  // 0 when unknown (e.g. a missing key)
  std::string key;
  std::string message;
  [[nodiscard]] std::string format() const;
};

class CaseError : public Error {
 public:
  explicit CaseError(std::vector<CaseIssue> issues);
  [[nodiscard]] const std::vector<CaseIssue>& issues() const noexcept { return issues_; }

 private:
  std::vector<CaseIssue> issues_;
};

// A trajectory or state file that does not follow the schema.
class SchemaError : public Error {
 public:
  using Error::Error;
};

// An engine that is missing, failed, timed out or produced unusable output.
class EngineError : public Error {
 public:
  EngineError(const std::string& message, std::string log_path = {},
              std::string log_tail = {});
  [[nodiscard]] const std::string& log_path() const noexcept { return log_path_; }
  [[nodiscard]] const std::string& log_tail() const noexcept { return log_tail_; }

 private:
  std::string log_path_;
  std::string log_tail_;
};

// A simulation that became unphysical (NaN, excessive overlap).
class BlowUpError : public EngineError {
 public:
  using EngineError::EngineError;
};

// A request this build cannot serve (e.g. an engine whose adapter is not
// implemented yet). Distinct so callers never mistake it for a result.
class NotAvailableError : public Error {
 public:
  using Error::Error;
};

}  // namespace dembench
