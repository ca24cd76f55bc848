// Engine capabilities and the check that refuses a case before the run.
#include <fmt/format.h>

#include <algorithm>

#include "dembench/engine.hpp"
#include "dembench/error.hpp"

namespace dembench {
namespace {

const char* name_of(CaseKind k) { return k == CaseKind::shear ? "shear" : "collision"; }
const char* name_of(Boundary b) {
  return b == Boundary::constant_pressure ? "constant_pressure" : "constant_volume";
}
const char* name_of(GravityMode m) { return to_string(m); }
const char* name_of(const std::string& s) { return s.c_str(); }

template <class T>
bool contains(const std::vector<T>& v, T x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}
bool contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

template <class T>
std::string listed(const std::vector<T>& v) {
  std::string out;
  for (const auto& x : v) out += fmt::format("{}'{}'", out.empty() ? "" : ", ", name_of(x));
  return out.empty() ? "none" : out;
}

template <class T>
void require(const Capabilities& caps, const Case& c, const std::vector<T>& supported, T value,
             const char* key) {
  if (contains(supported, value)) return;
  throw EngineError(fmt::format(
      "Engine '{}' cannot run case '{}': its {} is '{}', and the engine supports only {}.", caps.engine,
      c.name, key, name_of(value), listed(supported)));
}

}  // namespace

bool Capabilities::supports(CaseKind k) const { return contains(case_kinds, k); }
bool Capabilities::supports(GravityMode m) const { return contains(gravity_modes, m); }
bool Capabilities::supports(Boundary b) const { return contains(boundaries, b); }
bool Capabilities::runs_law(const std::string& law) const { return law.empty() || contains(contact_laws, law); }
std::string Capabilities::own_law() const { return contact_laws.empty() ? std::string{} : contact_laws.front(); }
int Capabilities::ranks_for(int ranks) const { return std::clamp(ranks, 1, std::max(1, max_ranks)); }

void check_supported(const Capabilities& caps, const Case& c, const RunOptions& options) {
  require(caps, c, caps.case_kinds, c.kind, "case.kind");
  if (!c.contact.law.empty()) require(caps, c, caps.contact_laws, c.contact.law, "contact.law");
  if (c.kind == CaseKind::shear) {
    require(caps, c, caps.gravity_modes, c.shear.gravity.mode, "gravity.mode");
    require(caps, c, caps.boundaries, c.shear.driving.boundary, "driving.boundary");
  }
  if (options.ranks > caps.max_ranks)
    throw EngineError(fmt::format(
        "Engine '{}' cannot run case '{}' on {} MPI ranks (option --ranks): it runs on at most {}.",
        caps.engine, c.name, options.ranks, caps.max_ranks));
}

}  // namespace dembench
