// The one verdict rule of design §8, used by every check: a claim is judged on
// the 95 % interval of what it measures, never on the point estimate, so a
// fit the data cannot determine can neither pass nor fail.
#include <cmath>

#include <fmt/format.h>

#include "dembench/validation/checks.hpp"

namespace dembench::validation {
namespace {

std::string bound(double v) {
  if (v == INFINITY) return "∞";
  if (v == -INFINITY) return "-∞";
  return fmt::format("{:.3g}", v);
}

std::string reason(const Condition& c, CheckStatus s) {
  const std::string who = c.name.empty() ? "" : c.name + ": ";
  if (std::isnan(c.ci.lo) || std::isnan(c.ci.hi))
    return who + "no 95 % interval (too little data to estimate it)";
  const std::string ci = format_range(c.ci), acc = format_range(c.accepted);
  if (s == CheckStatus::fail) return fmt::format("{}95 % interval {} lies outside the accepted range {}", who, ci, acc);
  return fmt::format("{}95 % interval {} straddles the accepted range {}", who, ci, acc);
}

}  // namespace

Interval gaussian_interval(double value, double standard_error) {
  if (!std::isfinite(value) || !std::isfinite(standard_error) || standard_error < 0.0)
    return {NAN, NAN};
  return {value - kZ95 * standard_error, value + kZ95 * standard_error};
}

CheckStatus interval_status(const Interval& ci, const Interval& accepted) {
  // An interval may be open at one end (beta when the slope may be zero),
  // but never missing an end.
  if (std::isnan(ci.lo) || std::isnan(ci.hi) || ci.lo > ci.hi) return CheckStatus::inconclusive;
  if (ci.lo >= accepted.lo && ci.hi <= accepted.hi) return CheckStatus::pass;
  if (ci.hi < accepted.lo || ci.lo > accepted.hi) return CheckStatus::fail;
  return CheckStatus::inconclusive;
}

std::string format_range(const Interval& r) {
  return fmt::format("{}{}, {}{}", std::isinf(r.lo) ? "(" : "[", bound(r.lo), bound(r.hi),
                     std::isinf(r.hi) ? ")" : "]");
}

CheckStatus combine(std::initializer_list<CheckStatus> parts) {
  bool all_pass = true;
  for (const CheckStatus s : parts) {
    if (s == CheckStatus::fail) return CheckStatus::fail;
    all_pass = all_pass && s == CheckStatus::pass;
  }
  return all_pass ? CheckStatus::pass : CheckStatus::inconclusive;
}

void judge(CheckResult& r, const std::vector<Condition>& conditions) {
  if (conditions.empty()) {
    r = inconclusive(r, "nothing to judge");
    return;
  }
  record_interval(r, conditions.front().ci, conditions.front().accepted);
  bool any_fail = false, all_pass = true;
  std::string why;
  for (const auto& c : conditions) {
    const CheckStatus s = interval_status(c.ci, c.accepted);
    any_fail = any_fail || s == CheckStatus::fail;
    all_pass = all_pass && s == CheckStatus::pass;
    if (s != CheckStatus::pass) why += (why.empty() ? "" : "; ") + reason(c, s);
  }
  r.status = any_fail ? CheckStatus::fail : all_pass ? CheckStatus::pass : CheckStatus::inconclusive;
  if (!why.empty()) r.detail = why + (r.detail.empty() ? "" : ". " + r.detail);
}

void record_interval(CheckResult& r, const Interval& ci, const Interval& accepted) {
  r.ci_lo = ci.lo;
  r.ci_hi = ci.hi;
  r.accept_lo = accepted.lo;
  r.accept_hi = accepted.hi;
}

CheckResult inconclusive(CheckResult r, const std::string& why) {
  r.status = CheckStatus::inconclusive;
  r.detail = why + (r.detail.empty() ? "" : ". " + r.detail);
  return r;
}

}  // namespace dembench::validation
