#pragma once
// rdem's own exceptions: the library does not depend on dembench::common, so
// adapters translate these into the suite's error types.
#include <stdexcept>
#include <string>

namespace rdem {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The simulation became unphysical (NaN, or an overlap above the stated
// fraction of R*). Carries the step and the particles involved.
class BlowUpError : public Error {
 public:
  BlowUpError(const std::string& message, long long step, long long id_a, long long id_b,
              double overlap)
      : Error(message), step_(step), id_a_(id_a), id_b_(id_b), overlap_(overlap) {}
  [[nodiscard]] long long step() const noexcept { return step_; }
  [[nodiscard]] long long id_a() const noexcept { return id_a_; }
  [[nodiscard]] long long id_b() const noexcept { return id_b_; }
  [[nodiscard]] double overlap() const noexcept { return overlap_; }

 private:
  long long step_;
  long long id_a_;
  long long id_b_;
  double overlap_;
};

}  // namespace rdem
