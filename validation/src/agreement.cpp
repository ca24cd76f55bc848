// Cross-engine agreement (design §8.5): every pair of engines, every case they
// both ran healthily, every listed observable. Inconclusive when no case is
// shared; otherwise the fraction of agreeing cases decides.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>

#include "dembench/validation/checks.hpp"

namespace dembench::validation {

void compare_engines(const std::vector<Observables>& runs, const Criteria& criteria,
                     SuiteResult& out) {
  const Criterion& c = criteria.at("agreement");
  const double sigma = c.number("sigma");
  // At sigma = 2 about 1 case in 20 disagrees by chance alone, so a campaign
  // of many cases is judged by the fraction agreeing, and by no case being
  // far out (beyond outlier_sigma and the tolerance).
  const double min_fraction = c.number_or("min_fraction", 1.0);
  const double outlier_sigma = c.number_or("outlier_sigma", sigma);
  std::vector<std::string> names;
  if (auto it = c.string_lists.find("observables"); it != c.string_lists.end()) names = it->second;
  // Case identity is the case file's hash; the first run of an engine on a
  // case represents it (repeats would need their own statistics).
  std::map<std::string, std::map<std::string, const Observables*>> by_case;
  std::map<std::string, std::string> case_names;
  std::set<std::string> engines;
  for (const auto& o : runs) {
    // Every engine is paired, so a pair without healthy shared cases shows
    // as inconclusive rather than vanishing.
    engines.insert(o.run.engine);
    if (!exclusion_reasons(o).empty()) continue;  // unhealthy runs enter no claim
    const std::string key = o.run.case_sha256.empty() ? o.run.case_name : o.run.case_sha256;
    by_case[key].emplace(o.run.engine, &o);
    case_names[key] = o.run.case_name;
  }
  const std::vector<std::string> eng(engines.begin(), engines.end());
  for (std::size_t a = 0; a < eng.size(); ++a) {
    for (std::size_t b = a + 1; b < eng.size(); ++b) {
      for (const auto& name : names) {
        const double rel_tol = c.number_or("relative_tolerance." + name, 0.0);
        CheckResult r;
        r.id = c.id;
        r.scope = fmt::format("{}: {} vs {}", name, eng[a], eng[b]);
        r.title = c.title;
        r.reproduces = c.reproduces;
        r.criterion = fmt::format(
            "|a-b| <= {} σ_combined or <= {:.3g} × mean in >= {:.0f}% of shared cases, none "
            "beyond {} σ and the tolerance",
            sigma, rel_tol, 100.0 * min_fraction, outlier_sigma);
        std::size_t shared = 0, agreed = 0;
        double worst = -1.0;
        bool outlier = false;
        std::string worst_case;
        for (const auto& [key, per_engine] : by_case) {
          const auto ia = per_engine.find(eng[a]);
          const auto ib = per_engine.find(eng[b]);
          if (ia == per_engine.end() || ib == per_engine.end()) continue;
          const auto ma = ia->second->values.find(name);
          const auto mb = ib->second->values.find(name);
          if (ma == ia->second->values.end() || mb == ib->second->values.end()) continue;
          if (!ma->second.valid() || !mb->second.valid()) continue;
          AgreementEntry e;
          e.observable = name;
          e.case_sha256 = key;
          e.case_name = case_names[key];
          e.engine_a = eng[a];
          e.engine_b = eng[b];
          e.a = ma->second.value;
          e.ua = std::isfinite(ma->second.uncertainty) ? ma->second.uncertainty : 0.0;
          e.b = mb->second.value;
          e.ub = std::isfinite(mb->second.uncertainty) ? mb->second.uncertainty : 0.0;
          const double diff = std::abs(e.a - e.b);
          const double comb = std::hypot(e.ua, e.ub);
          const double mean = 0.5 * (std::abs(e.a) + std::abs(e.b));
          e.normalised = comb > 0.0 ? diff / comb : (diff > 0.0 ? INFINITY : 0.0);
          e.relative = mean > 0.0 ? diff / mean : 0.0;
          e.agree = diff <= sigma * comb || diff <= rel_tol * mean;
          ++shared;
          if (e.agree) ++agreed;
          if (diff > outlier_sigma * comb && diff > rel_tol * mean) outlier = true;
          if (e.normalised > worst) {
            worst = e.normalised;
            worst_case = e.case_name;
          }
          out.agreement.push_back(e);
        }
        if (shared == 0) {
          r.status = CheckStatus::inconclusive;
          r.detail = "no case measured by both engines (healthy runs only)";
        } else {
          r.value = static_cast<double>(agreed) / static_cast<double>(shared);
          r.uncertainty = kNaN;
          r.status = r.value >= min_fraction && !outlier ? CheckStatus::pass : CheckStatus::fail;
          r.detail = fmt::format("{}/{} cases agree; largest |a-b|/σ = {:.3g} ({})", agreed,
                                 shared, worst, worst_case);
        }
        out.agreement_checks.push_back(r);
      }
    }
  }
}

}  // namespace dembench::validation
