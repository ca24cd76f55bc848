#include "dembench/series_checks.hpp"

#include <cmath>

namespace dembench {

std::optional<std::size_t> first_not_positive(const std::vector<double>& v) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!(v[i] > 0.0 && std::isfinite(v[i]))) return i;
  return std::nullopt;
}

std::optional<std::size_t> first_out_of_order(const std::vector<double>& t, bool strictly) {
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (!std::isfinite(t[k])) return k;
    if (k > 0 && (strictly ? !(t[k] > t[k - 1]) : t[k] < t[k - 1])) return k;
  }
  return std::nullopt;
}

}  // namespace dembench
