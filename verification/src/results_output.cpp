// The suite's results as JSON (for the report and the plot script) and as a
// text table (for the terminal).
#include <fstream>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "dembench/error.hpp"
#include "dembench/verification/suite.hpp"

namespace fs = std::filesystem;

namespace dembench::verification {

namespace {

// JSON has no NaN or infinity; a quantity that could not be measured is null.
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json vec(const Vec3& v) { return {number(v.x()), number(v.y()), number(v.z())}; }

nlohmann::json job_json(const JobResult& j) {
  const auto& t = j.theory;
  const auto& m = j.measured;
  // Maw et al.'s normalised incidence and rebound: slip over mu (1 + e) v_n.
  const double psi1 = t.maw_scale > 0 ? t.slip0 / t.maw_scale : 0.0;
  const double psi2 = t.maw_scale > 0 ? m.slip_after / t.maw_scale : 0.0;
  return {
      {"engine", j.engine},
      {"test", j.test},
      {"job", j.job},
      {"case", j.case_name},
      {"trajectory", j.trajectory.string()},
      {"wall_seconds", number(j.wall_seconds)},
      {"theory",
       {{"effective_modulus", number(t.y_eff)}, {"effective_radius", number(t.r_eff)},
        {"effective_mass", number(t.m_eff)}, {"friction", number(t.mu)}, {"restitution", number(t.e)},
        {"normal_speed", number(t.v_n0)}, {"slip", number(t.slip0)}, {"radius_a", number(t.r_a)},
        {"max_overlap", number(t.delta_max)}, {"max_force", number(t.force_max)},
        {"contact_time", number(t.contact_time)}, {"maw_scale", number(t.maw_scale)},
        {"sliding_ratio", number(t.sliding_ratio)}, {"sliding_velocity_a_y", number(t.v_ay)},
        {"sliding_spin_a_z", number(t.w_az)}, {"sliding_slip_after", number(t.slip_after)}}},
      {"measured",
       {{"restitution", number(m.restitution)}, {"max_overlap", number(m.max_overlap)},
        {"max_force", number(m.max_force)}, {"contact_time", number(m.contact_time)},
        {"velocity_a", vec(m.v_a)}, {"angular_velocity_a", vec(m.w_a)}, {"velocity_b", vec(m.v_b)},
        {"angular_velocity_b", vec(m.w_b)}, {"slip_after", number(m.slip_after)},
        {"abs_normal_impulse", number(m.abs_normal_impulse)}, {"tangential_impulse", number(m.tangential_impulse)}}},
      {"normalised", {{"incidence", number(psi1)}, {"rebound", number(psi2)}}},
  };
}

}  // namespace

void write_results_json(const fs::path& file, const Suite& suite, const SuiteResult& results) {
  nlohmann::json root;
  root["schema"] = "dembench-verification";
  root["schema_version"] = {1, 0};
  root["criteria_file"] = suite.file.string();
  root["engines"] = results.engines;
  root["all_pass"] = results.all_pass();
  auto& tests = root["tests"] = nlohmann::json::array();
  for (const auto& t : suite.tests) {
    std::vector<std::string> files;
    for (const auto& f : t.files) files.push_back(f.string());
    tests.push_back({{"number", t.number}, {"title", t.title}, {"sweep", t.sweep}, {"files", files}});
  }
  auto& criteria = root["criteria"] = nlohmann::json::array();
  for (const auto& c : suite.criteria) {
    nlohmann::json eng = nlohmann::json::object();
    for (const auto& [name, o] : c.engine) eng[name] = {{"tolerance", o.tolerance}, {"note", o.note}};
    criteria.push_back({{"name", c.name}, {"tests", c.tests}, {"quantity", c.quantity}, {"error", c.error},
                        {"applies", c.applies}, {"tolerance", c.tolerance}, {"source", c.source},
                        {"engine", eng}});
  }
  auto& jobs = root["jobs"] = nlohmann::json::array();
  for (const auto& j : results.jobs) jobs.push_back(job_json(j));
  auto& checks = root["checks"] = nlohmann::json::array();
  for (const auto& c : results.checks)
    checks.push_back({{"engine", c.engine}, {"test", c.test}, {"job", c.job}, {"criterion", c.criterion},
                      {"quantity", c.quantity}, {"measured", number(c.measured)}, {"theory", number(c.theory)},
                      {"error", number(c.error)}, {"tolerance", c.tolerance}, {"pass", c.pass}, {"note", c.note}});
  fs::create_directories(file.parent_path().empty() ? fs::path(".") : file.parent_path());
  const fs::path partial = file.string() + ".partial";
  {
    std::ofstream out(partial);
    out << root.dump(2) << '\n';
    if (!out) throw Error(fmt::format("Cannot write the verification results to '{}'.", partial.string()));
  }
  fs::rename(partial, file);
}

std::string format_table(const SuiteResult& results) {
  std::string out = fmt::format("{:<9} {:>4}  {:<16} {:<42} {:>13} {:>13} {:>10} {:>8}  {}\n", "engine", "test",
                                "job", "criterion", "measured", "theory", "error", "tol", "verdict");
  for (const auto& c : results.checks)
    out += fmt::format("{:<9} {:>4}  {:<16} {:<42} {:>13.6g} {:>13.6g} {:>+10.2e} {:>8.2g}  {}\n", c.engine, c.test,
                       c.job.substr(0, 16), c.criterion, c.measured, c.theory, c.error, c.tolerance,
                       c.pass ? "pass" : "FAIL");
  return out;
}

}  // namespace dembench::verification
