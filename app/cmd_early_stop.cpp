// dembench early-stop TRAJ-or-DIR... [--target NAME=REL ...]: the early stop
// (docs/design.md §7) replayed on finished trajectories: where each run
// would have stopped, the part of its production that saves, and each
// target's shift (early minus full value, in the full run's standard errors).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "dembench/case.hpp"
#include "dembench/error.hpp"
#include "dembench/output_file.hpp"
#include "dembench/trajectory.hpp"
#include "dembench/validation/early_stop.hpp"
#include "dembench/validation/report.hpp"

namespace dembench::cli {

namespace {

namespace fs = std::filesystem;

struct EarlyStopArgs {
  std::vector<std::string> inputs;
  std::vector<std::string> targets;  // NAME=REL
  double min_strain = 0.0;
  CLI::Option* min_strain_given = nullptr;
  double check_interval = 0.0;
  CLI::Option* check_interval_given = nullptr;
  std::string output;
};

// Trajectory files: each file given, and every traj.h5 under each folder.
std::vector<fs::path> trajectories(const std::vector<std::string>& inputs) {
  std::vector<fs::path> out;
  for (const auto& in : inputs) {
    if (!fs::is_directory(in)) {
      out.emplace_back(in);
      continue;
    }
    const std::vector<fs::path> found = validation::find_files_named(in, "traj.h5");
    if (found.empty()) throw Error(fmt::format("The folder {} holds no traj.h5 to replay the early stop on.", in));
    out.insert(out.end(), found.begin(), found.end());
  }
  return out;
}

// One --target, NAME=REL; nullopt when it is not one. The names and the
// positivity are the case reader's rule for protocol.target_uncertainty.
std::optional<std::pair<std::string, double>> parse_target(const std::string& g) {
  const auto eq = g.find('=');
  if (eq == std::string::npos) return std::nullopt;
  const std::string name = g.substr(0, eq);
  const auto& allowed = early_stop_observables();
  if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) return std::nullopt;
  double v = 0.0;
  try {
    std::size_t used = 0;
    v = std::stod(g.substr(eq + 1), &used);
    if (used != g.size() - eq - 1) return std::nullopt;
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (!(v > 0.0) || !std::isfinite(v)) return std::nullopt;
  return std::make_pair(name, v);
}

// Checked where the option is read, so a bad one is a usage error (exit 2).
CLI::Validator target_validator() {
  return CLI::Validator(
      [](const std::string& g) -> std::string {
        if (parse_target(g)) return {};
        return fmt::format("--target '{}' must be NAME=REL with REL a positive fraction and NAME one of '{}'", g,
                           fmt::join(early_stop_observables(), "', '"));
      },
      "NAME=REL");
}

std::map<std::string, double> parse_targets(const std::vector<std::string>& given) {
  std::map<std::string, double> t;
  for (const auto& g : given) {
    const auto target = parse_target(g);
    if (!target) throw Error(fmt::format("The early-stop option --target '{}' is not NAME=REL.", g));
    t[target->first] = target->second;
  }
  return t;
}

// The trajectory's own case, with the command line's targets and strains.
Case case_to_judge(const fs::path& traj, const EarlyStopArgs& a, const std::map<std::string, double>& targets) {
  Case c = parse_case(TrajectoryReader(traj).header().case_text, traj.string() + " /case");
  Protocol& p = c.shear.protocol;
  if (!targets.empty()) p.target_uncertainty = targets;
  if (*a.min_strain_given) p.min_strain = a.min_strain;
  if (*a.check_interval_given) p.check_interval_strain = a.check_interval;
  if (p.target_uncertainty.empty())
    throw Error(fmt::format("{}: its case sets no protocol.target_uncertainty; give --target NAME=REL.", traj.string()));
  return c;
}

double shift(const validation::EarlyStopReplay& r, const std::string& name) {
  if (!r.stopped || !r.early.values.count(name) || !r.full.values.count(name)) return validation::kNaN;
  const auto& f = r.full.values.at(name);
  return (r.early.values.at(name).value - f.value) / f.uncertainty;
}

void run_early_stop(const EarlyStopArgs& a) {
  const auto targets = parse_targets(a.targets);
  nlohmann::json rows = nlohmann::json::array();
  double saved_prod = 0.0, prod = 0.0, saved_total = 0.0, total = 0.0;
  for (const fs::path& traj : trajectories(a.inputs)) {
    const Case c = case_to_judge(traj, a, targets);
    const validation::EarlyStopReplay r = validation::replay_early_stop(traj, c);
    const double production = r.end_time - r.production_start;
    prod += production;
    total += r.end_time;
    saved_prod += r.saved_production * production;
    saved_total += r.saved_total * r.end_time;
    nlohmann::json row = {{"trajectory", traj.string()}, {"stopped", r.stopped},
                          {"stop_strain", r.stopped ? nlohmann::json(r.stop_strain) : nlohmann::json()},
                          {"end_strain", r.end_strain}, {"saved_production", r.saved_production},
                          {"saved_total", r.saved_total}, {"reason", r.reason}};
    std::string shifts;
    for (const auto& [name, rel] : c.shear.protocol.target_uncertainty) {
      const double s = shift(r, name);
      row["shift_sigma"][name] = std::isfinite(s) ? nlohmann::json(s) : nlohmann::json();
      shifts += fmt::format(" {}={:+.2f}", name, s);
    }
    rows.push_back(row);
    fmt::print("{}: {} max {:.3g}, saves {:.1f} % of production;{}\n", traj.string(),
               r.stopped ? fmt::format("stops at strain {:.3g},", r.stop_strain) : std::string("runs to"),
               r.end_strain, 100.0 * r.saved_production, r.stopped ? shifts : " " + r.reason);
  }
  const double fp = prod > 0.0 ? saved_prod / prod : 0.0, ft = total > 0.0 ? saved_total / total : 0.0;
  fmt::print("total: {:.1f} % of the production time saved, {:.1f} % of the whole runs' (pre-shear included)\n",
             100.0 * fp, 100.0 * ft);
  if (!a.output.empty())
    write_text_file_atomically(a.output, nlohmann::json{{"runs", rows}, {"saved_production", fp},
                                                        {"saved_total", ft}}.dump(2) + "\n");
}

}  // namespace

void register_early_stop(CLI::App& app) {
  auto args = std::make_shared<EarlyStopArgs>();
  auto* cmd = app.add_subcommand(
      "early-stop", "Replay the early stop (protocol.target_uncertainty) on finished trajectories: where each "
                    "would have stopped, what it saves, and how far each target moved.");
  cmd->add_option("inputs", args->inputs, "Trajectory files, or folders searched for traj.h5")->required();
  cmd->add_option("--target", args->targets,
                  "NAME=REL: a relative target (replaces the case's own); repeat for several")
      ->check(target_validator());
  args->min_strain_given = cmd->add_option("--min-strain", args->min_strain, "Override protocol.min_strain");
  args->check_interval_given = cmd->add_option("--check-interval", args->check_interval,
                                               "Override protocol.check_interval_strain")->check(positive());
  cmd->add_option("-o,--output", args->output, "JSON file for the table");
  cmd->callback([args] { run_early_stop(*args); });
}

}  // namespace dembench::cli
