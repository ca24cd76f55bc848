#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "dembench/output_file.hpp"
#include "dembench/error.hpp"
#include "dembench/validation/observables.hpp"

namespace dembench::validation {
namespace {

using nlohmann::json;

// JSON has no NaN: absent numbers are written as null and read back as NaN.
json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
double get_num(const json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) return kNaN;
  return it->get<double>();
}
long long get_int(const json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) return 0;
  return it->get<long long>();
}
std::string get_str(const json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_string()) return {};
  return it->get<std::string>();
}

json health_json(const RunHealth& h) {
  return {{"judged", h.judged},
          {"healthy", h.healthy},
          {"settling", h.settling},
          {"reasons", h.reasons},
          {"top_expected", num(h.top_expected)},
          {"top_measured", num(h.top_measured)},
          {"bottom_expected", num(h.bottom_expected)},
          {"bottom_measured", num(h.bottom_measured)},
          {"pressure_tolerance", num(h.pressure_tolerance)},
          {"gap_drift", num(h.gap_drift)},
          {"gap_drift_err", num(h.gap_drift_err)},
          {"gap_drift_max", num(h.gap_drift_max)}};
}

// Observables 1.0 files have no health: read as not judged, so that no claim
// uses them unawares.
RunHealth health_from_json(const json& j) {
  RunHealth h;
  h.judged = j.value("judged", false);
  h.healthy = h.judged && j.value("healthy", false);
  h.settling = h.judged && !h.healthy && j.value("settling", false);
  if (const auto it = j.find("reasons"); it != j.end() && it->is_array())
    for (const auto& r : *it)
      if (r.is_string()) h.reasons.push_back(r.get<std::string>());
  if (!h.judged && h.reasons.empty())
    h.reasons.push_back("The observables file records no run health (schema 1.0).");
  h.top_expected = get_num(j, "top_expected");
  h.top_measured = get_num(j, "top_measured");
  h.bottom_expected = get_num(j, "bottom_expected");
  h.bottom_measured = get_num(j, "bottom_measured");
  h.pressure_tolerance = get_num(j, "pressure_tolerance");
  h.gap_drift = get_num(j, "gap_drift");
  h.gap_drift_err = get_num(j, "gap_drift_err");
  h.gap_drift_max = get_num(j, "gap_drift_max");
  return h;
}

}  // namespace

const Measurement& Observables::at(const std::string& name) const {
  const auto it = values.find(name);
  if (it == values.end())
    throw Error(fmt::format("Observable '{}' was not measured for case '{}' on engine '{}'.", name,
                            run.case_name, run.engine));
  return it->second;
}

double Observables::value(const std::string& name) const {
  const auto it = values.find(name);
  return it == values.end() ? kNaN : it->second.value;
}

json to_json(const Observables& o) {
  const RunInfo& r = o.run;
  json j;
  j["schema"] = kObservablesSchema;
  j["schema_version"] = {kObservablesSchemaMajor, kObservablesSchemaMinor};
  j["engine"] = r.engine;
  j["engine_version"] = r.engine_version;
  j["case_name"] = r.case_name;
  j["case_sha256"] = r.case_sha256;
  j["contact_law"] = r.contact_law;
  j["conditions_sha256"] = r.conditions_sha256;
  j["source"] = r.source;
  j["run"] = {{"diameter", num(r.diameter)},
              {"rho_light", num(r.rho_light)},
              {"rho_heavy", num(r.rho_heavy)},
              {"g", num(r.g)},
              {"gravity", r.gravity_mode},
              {"bed_gravity", num(r.bed_gravity)},
              {"intruder_gravity", num(r.intruder_gravity)},
              {"boundary", r.constant_volume ? "constant_volume" : "constant_pressure"},
              {"pressure_setpoint", num(r.pressure_setpoint)},
              {"top_velocity", num(r.top_velocity)},
              {"stiffness_scale", num(r.stiffness_scale)},
              {"rigidity_kappa", num(r.rigidity_kappa)},
              {"restitution", num(r.restitution)},
              {"dt", num(r.dt)},
              {"lx", num(r.lx)},
              {"lz", num(r.lz)},
              {"preshear_time", num(r.preshear_time)},
              {"steps", r.steps},
              {"loop_seconds", num(r.loop_seconds)},
              {"n", {{"total", r.n_total}, {"bed", r.n_bed}, {"intruder", r.n_intruder},
                     {"wall", r.n_wall}}}};
  const SteadyWindow& w = o.window;
  j["window"] = {{"stage_start", num(w.stage_start)}, {"t_start", num(w.t_start)},
                 {"t_end", num(w.t_end)},             {"frames", w.frames},
                 {"wall_samples", w.wall_samples},    {"dropped_blocks", w.dropped_blocks},
                 {"test_blocks", w.test_blocks},      {"end_reason", w.end_reason}};
  j["health"] = health_json(o.health);
  json vals = json::object();
  for (const auto& [name, m] : o.values) {
    json e = {{"value", num(m.value)}, {"uncertainty", num(m.uncertainty)},
              {"unit", m.unit},        {"method", m.method}};
    if (m.block_size > 0) {
      e["tau_int"] = num(m.tau_int);
      e["tau_int_seconds"] = num(m.tau_int_seconds);
      e["block_size"] = m.block_size;
    }
    if (m.blocks > 0) e["blocks"] = m.blocks;
    if (m.samples > 0) e["samples"] = m.samples;
    if (std::isfinite(m.spread)) e["spread"] = m.spread;
    vals[name] = e;
  }
  j["observables"] = vals;
  return j;
}

Observables observables_from_json(const json& j, const std::string& label) {
  if (!j.is_object() || get_str(j, "schema") != kObservablesSchema)
    throw SchemaError(fmt::format("{} is not a dembench observables file (schema '{}').", label,
                                  kObservablesSchema));
  const auto v = j.find("schema_version");
  if (v == j.end() || !v->is_array() || v->size() != 2 || (*v)[0] != kObservablesSchemaMajor)
    throw SchemaError(fmt::format("{}: unsupported schema_version (this build reads {}.x).", label,
                                  kObservablesSchemaMajor));
  Observables o;
  RunInfo& r = o.run;
  r.engine = get_str(j, "engine");
  r.engine_version = get_str(j, "engine_version");
  r.case_name = get_str(j, "case_name");
  r.case_sha256 = get_str(j, "case_sha256");
  r.contact_law = get_str(j, "contact_law");
  r.conditions_sha256 = get_str(j, "conditions_sha256");
  r.source = get_str(j, "source");
  const json run = j.value("run", json::object());
  r.diameter = get_num(run, "diameter");
  r.rho_light = get_num(run, "rho_light");
  r.rho_heavy = get_num(run, "rho_heavy");
  r.g = get_num(run, "g");
  r.gravity_mode = get_str(run, "gravity");
  r.bed_gravity = get_num(run, "bed_gravity");
  r.intruder_gravity = get_num(run, "intruder_gravity");
  r.constant_volume = get_str(run, "boundary") == "constant_volume";
  r.pressure_setpoint = get_num(run, "pressure_setpoint");
  r.top_velocity = get_num(run, "top_velocity");
  r.stiffness_scale = get_num(run, "stiffness_scale");
  r.rigidity_kappa = get_num(run, "rigidity_kappa");
  r.restitution = get_num(run, "restitution");
  r.dt = get_num(run, "dt");
  r.lx = get_num(run, "lx");
  r.lz = get_num(run, "lz");
  r.preshear_time = get_num(run, "preshear_time");
  r.steps = get_int(run, "steps");
  r.loop_seconds = get_num(run, "loop_seconds");
  fill_gravity(r);
  const json nn = run.value("n", json::object());
  r.n_total = get_int(nn, "total");
  r.n_bed = get_int(nn, "bed");
  r.n_intruder = get_int(nn, "intruder");
  r.n_wall = get_int(nn, "wall");
  const json w = j.value("window", json::object());
  o.window.stage_start = get_num(w, "stage_start");
  o.window.t_start = get_num(w, "t_start");
  o.window.t_end = get_num(w, "t_end");
  o.window.frames = get_int(w, "frames");
  o.window.wall_samples = get_int(w, "wall_samples");
  o.window.dropped_blocks = get_int(w, "dropped_blocks");
  o.window.test_blocks = get_int(w, "test_blocks");
  o.window.end_reason = get_str(w, "end_reason");
  o.health = health_from_json(j.value("health", json::object()));
  const json vals = j.value("observables", json::object());
  if (!vals.is_object())
    throw SchemaError(fmt::format("{}: 'observables' is not an object.", label));
  for (const auto& [name, e] : vals.items()) {
    Measurement m;
    m.value = get_num(e, "value");
    m.uncertainty = get_num(e, "uncertainty");
    m.unit = get_str(e, "unit");
    m.method = get_str(e, "method");
    m.tau_int = get_num(e, "tau_int");
    m.tau_int_seconds = get_num(e, "tau_int_seconds");
    m.block_size = get_int(e, "block_size");
    m.blocks = get_int(e, "blocks");
    m.samples = get_int(e, "samples");
    m.spread = get_num(e, "spread");
    o.values[name] = m;
  }
  return o;
}

Observables read_observables(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(fmt::format("Cannot open observables file {}.", file.string()));
  json j;
  try {
    in >> j;
  } catch (const json::exception& e) {
    throw SchemaError(fmt::format("{} is not valid JSON: {}", file.string(), e.what()));
  }
  return observables_from_json(j, file.string());
}


void write_observables(const std::filesystem::path& file, const Observables& o) {
  write_text_file_atomically(file, to_json(o).dump(2) + "\n");
}

std::string format_table(const Observables& o) {
  std::ostringstream s;
  s << fmt::format("case {} ({}), engine {} {}\n", o.run.case_name,
                   o.run.case_sha256.substr(0, 12), o.run.engine, o.run.engine_version);
  s << fmt::format("window t = {:.4g} .. {:.4g} s (stages from {:.4g} s; {} frames, {} wall "
                   "samples; {} leading block(s) dropped; ends: {})\n",
                   o.window.t_start, o.window.t_end, o.window.stage_start, o.window.frames,
                   o.window.wall_samples, o.window.dropped_blocks, o.window.end_reason);
  s << fmt::format("N = {} ({} bed, {} intruders, {} wall); dt = {:.4g} s; stiffness scale {}; "
                   "kappa = {:.4g}\n",
                   o.run.n_total, o.run.n_bed, o.run.n_intruder, o.run.n_wall, o.run.dt,
                   o.run.stiffness_scale, o.run.rigidity_kappa);
  s << (o.health.healthy ? std::string("health: healthy") : std::string("health: UNHEALTHY"))
    << fmt::format(" (top {:.4g} of {:.4g} Pa, bottom {:.4g} of {:.4g} Pa, drift {:+.2f} %)\n",
                   o.health.top_measured, o.health.top_expected, o.health.bottom_measured,
                   o.health.bottom_expected, 100.0 * o.health.gap_drift);
  for (const auto& r : o.health.reasons) s << "  " << r << "\n";
  s << fmt::format("{:<30} {:>14} {:>12} {:<6} {:>10} {:>7}  {}\n", "observable", "value",
                   "uncertainty", "unit", "tau_int", "blocks", "method");
  for (const auto& [name, m] : o.values) {
    s << fmt::format("{:<30} {:>14.6g} {:>12.3g} {:<6} {:>10} {:>7}  {}\n", name, m.value,
                     m.uncertainty, m.unit,
                     std::isfinite(m.tau_int) ? fmt::format("{:.3g}", m.tau_int) : "",
                     m.blocks > 0 ? std::to_string(m.blocks) : "", m.method);
  }
  return s.str();
}

}  // namespace dembench::validation
