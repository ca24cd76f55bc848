// The YADE engine: writes the run folder, runs the driver as a subprocess and
// converts its output. Physics mapping: yade_script.cpp; README.md.
#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <sstream>
#include <system_error>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "dembench/adapter_support.hpp"
#include "dembench/engine_factories.hpp"
#include "dembench/error.hpp"
#include "dembench/subprocess.hpp"
#include "yade_driver_source.hpp"
#include "yade_locate.hpp"
#include "yade_output.hpp"
#include "yade_script.hpp"

namespace dembench {
namespace {

// The name this engine is registered under (adapters/registry.cpp).
constexpr const char* kEngineName = "yade";

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::filesystem::path make_run_folder(const RunOptions& o) {
  if (!o.work_dir.empty()) {
    // Absolute: YADE runs inside this folder, so a relative path to the
    // driver script would be resolved twice.
    std::filesystem::create_directories(o.work_dir);
    return std::filesystem::absolute(o.work_dir);
  }
  static std::atomic<int> counter{0};
  const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
  auto dir = std::filesystem::temp_directory_path() /
             fmt::format("dembench-yade-{}-{}-{}", ::getpid(), stamp, counter++);
  std::filesystem::create_directories(dir);
  return dir;
}

void remove_stale(const yade::RunFiles& f) {
  std::error_code ec;
  for (const auto& p : {f.output, f.summary, f.error, f.progress})
    std::filesystem::remove(p, ec);
}

// Relays the driver's progress file while the process runs.
ProcessResult run_with_progress(const ProcessSpec& spec, const yade::RunFiles& files,
                                const RunOptions& o, double sim_time_end) {
  if (!o.progress) return run_process(spec);
  const auto start = std::chrono::steady_clock::now();
  return run_process_polling(spec, [&] {
    std::error_code ec;
    if (!std::filesystem::exists(files.progress, ec)) return;
    try {
      const auto j = nlohmann::json::parse(read_text(files.progress));
      Progress p;
      p.stage = j.value("stage", "");
      p.sim_time = j.value("time", 0.0);
      p.sim_time_end = sim_time_end;
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      p.steps_per_second = elapsed > 0 ? j.value("steps", 0.0) / elapsed : 0.0;
      o.progress(p);
    } catch (const nlohmann::json::exception&) {
      // A progress file caught mid-rename is skipped; the next poll reads it.
    }
  });
}

[[noreturn]] void fail_run(const ProcessResult& r, const yade::RunFiles& files, const RunOptions& o) {
  const std::string log = files.log.string();
  const std::string tail = log_tails({files.log});
  if (r.timed_out)
    throw EngineError(fmt::format("YADE did not finish within the timeout of {} s.", o.timeout.count()),
                      log, tail);
  std::error_code ec;
  if (std::filesystem::exists(files.error, ec)) {
    const std::string trace = read_text(files.error);
    const std::string msg = fmt::format(
        "The generated YADE script {} raised a Python exception (log {}):\n{}", files.driver.string(), log,
        trace);
    if (trace.find("blow-up:") != std::string::npos) throw BlowUpError(msg, log, trace);
    throw EngineError(msg, log, trace);
  }
  if (r.signalled)
    throw EngineError(fmt::format("YADE was killed by signal {}.", r.signal), log, tail);
  throw EngineError(fmt::format("YADE exited with status {}.", r.exit_code), log, tail);
}

Capabilities yade_capabilities() {
  Capabilities caps;
  caps.engine = kEngineName;
  caps.max_ranks = 1;
  caps.max_threads = 256;  // OpenMP (OMP_NUM_THREADS, yade -j)
  caps.contact_laws = {"yade"};  // Law2_ScGeom_MindlinPhys_Mindlin; README.md, "Mapping"
  caps.case_kinds = {CaseKind::shear, CaseKind::collision};
  caps.gravity_modes = {GravityMode::modified, GravityMode::intruder_weight, GravityMode::full};
  caps.boundaries = {Boundary::constant_pressure, Boundary::constant_volume};
  return caps;
}

class YadeEngine final : public Engine {
 public:
  [[nodiscard]] std::string name() const override { return kEngineName; }
  [[nodiscard]] Availability probe() const override { return yade::probe(); }
  [[nodiscard]] Capabilities capabilities() const override { return yade_capabilities(); }

  RunResult run(const Case& c, const State& state, const std::filesystem::path& out,
                const RunOptions& options) override {
    check_supported(capabilities(), c, options);
    const yade::Launcher launcher = yade::locate();
    const auto files = yade::RunFiles::in(make_run_folder(options));
    remove_stale(files);
    const nlohmann::json params = yade::make_driver_parameters(c, state, options, files, launcher.module_dir);
    write_text_file_atomically(files.driver, yade::driver_source());
    write_text_file_atomically(files.parameters, params.dump());

    ProcessSpec spec;
    spec.argv = yade::launch_argv(launcher, files.driver, files.parameters, options.threads);
    spec.work_dir = files.folder;
    spec.log = files.log;
    spec.timeout = options.timeout;
    spec.env = {{"OMP_NUM_THREADS", std::to_string(std::max(1, options.threads))},
                {"PYTHONDONTWRITEBYTECODE", "1"},
                {"PYTHONNOUSERSITE", "1"},
                {"DISPLAY", ""}};
    double sim_end = 0.0;
    for (const auto& s : params["stages"]) sim_end += s["steps"].get<double>() * params["dt"].get<double>();
    const ProcessResult r = run_with_progress(spec, files, options, sim_end);
    if (r.timed_out || r.signalled || r.exit_code != 0) fail_run(r, files, options);

    std::error_code ec;
    if (!std::filesystem::exists(files.summary, ec))
      throw EngineError(fmt::format("YADE finished but wrote no run summary {}.", files.summary.string()),
                        files.log.string(), log_tails({files.log}));
    const auto summary = nlohmann::json::parse(read_text(files.summary));
    RunResult result;
    result.log = files.log;
    result.timing.steps = summary.at("steps").get<std::int64_t>();
    result.timing.dt = summary.at("dt").get<double>();
    result.timing.loop_seconds = summary.at("loop_seconds").get<double>();
    result.timing.startup_seconds = summary.at("startup_seconds").get<double>();
    result.timing.threads = summary.at("threads").get<int>();
    result.timing.ranks = 1;
    // The plan turns output off for benchmarks (a step cap) too.
    if (!params["output"]["write"].get<bool>()) return result;

    const TrajectoryHeader header = trajectory_header(c, kEngineName, summary.at("yade_version").get<std::string>());
    result.timing = yade::convert_output(files.output, header, state.box, state.particles, out);
    result.trajectory = out;
    if (options.work_dir.empty()) std::filesystem::remove(files.output, ec);  // the log stays
    return result;
  }
};

}  // namespace

std::unique_ptr<Engine> make_yade_engine() { return std::make_unique<YadeEngine>(); }

}  // namespace dembench
