#include "bench_runner.hpp"

#include <fmt/format.h>
#include <sys/utsname.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <fstream>
#include <iostream>
#include <thread>

#include <Eigen/Dense>

#include "dembench/campaign.hpp"
#include "dembench/case.hpp"
#include "dembench/engine.hpp"
#include "dembench/error.hpp"
#include "dembench/reference_prepare.hpp"
#include "dembench/subprocess.hpp"
#include "engine_log.hpp"
#include "progress_line.hpp"

namespace dembench::cli {

namespace fs = std::filesystem;

State replicate_state(const State& tile, int kx, int kz) {
  State s = tile;
  const std::size_t n = tile.particles.size();
  auto& p = s.particles;
  p.id.clear();
  p.kind.clear();
  p.radius.clear();
  p.density.clear();
  p.material.clear();
  Frame f;
  f.time = tile.frames.front().time;
  const Frame& t0 = tile.frames.front();
  for (int ix = 0; ix < kx; ++ix)
    for (int iz = 0; iz < kz; ++iz) {
      const Vec3 shift(ix * tile.box.lx, 0.0, iz * tile.box.lz);
      for (std::size_t i = 0; i < n; ++i) {
        p.id.push_back(static_cast<std::int64_t>(p.id.size()));
        p.kind.push_back(tile.particles.kind[i]);
        p.radius.push_back(tile.particles.radius[i]);
        p.density.push_back(tile.particles.density[i]);
        p.material.push_back(tile.particles.material[i]);
        f.position.push_back(t0.position[i] + shift);
        f.velocity.push_back(t0.velocity[i]);
        f.angular_velocity.push_back(t0.angular_velocity[i]);
      }
    }
  s.frames = {f};
  s.contacts = {ContactList{}};  // history starts at zero in every engine anyway
  s.box.lx = tile.box.lx * kx;
  s.box.lz = tile.box.lz * kz;
  return s;
}

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

nlohmann::json environment(const BenchOptions& o) {
  utsname u{};
  uname(&u);
  std::string cpu = "unknown";
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);)
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  std::string revision = "unknown";
  if (auto out = capture_output({"git", "-C", DEMBENCH_SOURCE_DIR, "rev-parse", "--short", "HEAD"}))
    if (!out->empty() && out->find("fatal") == std::string::npos) revision = first_line(*out);
  return {{"host", u.nodename}, {"kernel", u.release}, {"cpu", cpu},
          {"cores", std::thread::hardware_concurrency()},
          {"compiler", fmt::format("{} {}", "g++", __VERSION__)}, {"git_revision", revision},
          {"threads", o.threads}, {"ranks", o.ranks}, {"steps", o.steps}, {"repeats", o.repeats}};
}

}  // namespace

void summarise(BenchResult& r) {
  // Ratios to the engine that declares itself the reference baseline.
  const std::string baseline = reference_engine_name();
  std::map<long long, double> reference;
  for (const auto& p : r.points)
    if (p.engine == baseline) reference[p.n] = p.particle_steps_per_second;
  std::map<std::string, std::vector<std::pair<double, double>>> log_points;
  for (auto& p : r.points) {
    p.ratio_to_reference = reference.count(p.n) != 0 && reference[p.n] > 0
                               ? p.particle_steps_per_second / reference[p.n] : 0.0;
    const double per_step = p.median_loop_seconds / static_cast<double>(p.steps);
    log_points[p.engine].emplace_back(std::log(static_cast<double>(p.n)), std::log(per_step));
  }
  r.exponents.clear();
  for (const auto& [engine, pts] : log_points) {
    if (pts.size() < 2) continue;
    Eigen::MatrixXd a(pts.size(), 2);
    Eigen::VectorXd b(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
      a(static_cast<Eigen::Index>(i), 0) = 1.0;
      a(static_cast<Eigen::Index>(i), 1) = pts[i].first;
      b(static_cast<Eigen::Index>(i)) = pts[i].second;
    }
    const Eigen::Vector2d x = a.colPivHouseholderQr().solve(b);
    double err = 0.0;
    if (pts.size() > 2) {
      const double rss = (a * x - b).squaredNorm();
      const Eigen::Matrix2d cov = (a.transpose() * a).inverse() * rss / static_cast<double>(pts.size() - 2);
      err = std::sqrt(cov(1, 1));
    }
    r.exponents[engine] = {x(1), err};
  }
}

namespace {

// An entry of --engines: ENGINE, or ENGINE:LAW to run it under that contact
// law (docs/contact_laws.md); the entry is the row's label either way.
struct EngineUnderLaw {
  std::string engine, law;
};
EngineUnderLaw engine_under_law(const std::string& entry) {
  const auto colon = entry.find(':');
  if (colon == std::string::npos) return {entry, {}};
  return {entry.substr(0, colon), entry.substr(colon + 1)};
}
Case under_law(Case c, const std::string& entry) {
  const std::string law = engine_under_law(entry).law;
  if (!law.empty()) c.contact.law = law;
  return c;
}

struct BenchRow {
  std::string engine;  // ENGINE or ENGINE:LAW, as given
  int threads = 1;
  std::string label;
};

// Every engine at every thread count it can use; one that cannot is left
// out of that count, and said so, rather than timed at fewer threads.
std::vector<BenchRow> bench_rows(const BenchOptions& o) {
  std::vector<BenchRow> rows;
  for (const int t : o.threads)
    for (const auto& e : o.engines) {
      const int most = engine_capabilities(engine_under_law(e).engine).max_threads;
      if (t > most) {
        fmt::print(stderr, "bench: {} uses at most {} thread(s): not run at {} threads\n", e, most, t);
        continue;
      }
      rows.push_back({e, t, t == 1 ? e : fmt::format("{}@{}t", e, t)});
    }
  return rows;
}

}  // namespace

BenchResult run_bench(const BenchOptions& o) {
  BenchResult r;
  r.environment = environment(o);
  const Case tile_case = load_case(o.case_file);
  const State tile = [&] {
    if (!o.state_file.empty()) return read_state(o.state_file);
    fmt::print(stderr, "bench: preparing the tile state from {}\n", o.case_file.string());
    ProgressLine line;
    State s = prepare_shear_state(tile_case, [&line](const Progress& p) { line(p); }, 1);
    line.finish();
    return s;
  }();
  const auto n0 = static_cast<long long>(tile.particles.size());
  for (const auto& engine_name : o.engines) {
    auto engine = make_engine(engine_under_law(engine_name).engine);
    const auto a = engine->probe();
    if (!a.found || !a.runnable)
      throw EngineError(fmt::format("Engine '{}' cannot be benchmarked: {}", engine_name,
                                    a.found ? "its adapter cannot run cases in this build." : a.reason));
    // What was timed: each engine's version and, where it says, its build
    // (for reference_dem, the copy of its force pass).
    r.environment["engines"][engine_name] = {{"version", a.version}, {"build", a.build}};
    // Refused before any run, not after the first sizes.
    check_supported(engine->capabilities(), under_law(tile_case, engine_name));
  }
  const std::vector<BenchRow> rows = bench_rows(o);
  RunCounter counter("bench");
  counter.set_total(o.sizes.size() * rows.size() * static_cast<std::size_t>(std::max(o.repeats, 0)));
  for (const long long target : o.sizes) {
    // Tiles kx by kz, as square as the target allows.
    const double copies = std::max(1.0, static_cast<double>(target) / static_cast<double>(n0));
    const int kx = std::max(1, static_cast<int>(std::lround(std::sqrt(copies))));
    const int kz = std::max(1, static_cast<int>(std::lround(copies / kx)));
    const State state = replicate_state(tile, kx, kz);
    const double d = tile_case.shear.geometry.diameter;
    const Case c = apply_overrides(
        tile_case,
        {{"geometry.box_x_d", fmt::format("{:.17g}", state.box.lx / d)},
         {"geometry.box_z_d", fmt::format("{:.17g}", state.box.lz / d)},
         {"case.name", fmt::format("\"{}-x{}z{}\"", tile_case.name, kx, kz)}},
        fmt::format("{} tiled {}x{}", o.case_file.string(), kx, kz));
    const auto n = static_cast<long long>(state.particles.size());
    // The repeats take the engines in turn (reference, LIGGGHTS, reference,
    // ...), so that a slow or fast phase of the machine falls on each alike
    // rather than on one engine's repeats; the ratios of medians are then
    // from the same minutes.
    std::vector<BenchPoint> points(rows.size());
    for (int rep = 0; rep < o.repeats; ++rep) {
      for (std::size_t k = 0; k < rows.size(); ++k) {
        const auto& [engine_name, threads, label] = rows[k];
        BenchPoint& p = points[k];
        p.engine = label;
        p.threads = threads;
        p.n = n;
        const Case run_case = under_law(c, engine_name);
        auto engine = make_engine(engine_under_law(engine_name).engine);
        RunOptions ro;
        ro.threads = threads;
        ro.ranks = engine->capabilities().ranks_for(o.ranks);
        ro.write_output = false;
        ro.max_steps = o.steps;
        ro.timeout = std::chrono::seconds(o.timeout_seconds);
        ro.work_dir = o.work_dir / fmt::format("{}-n{}-t{}-r{}", engine_under_law(engine_name).engine,
                                               n, threads, rep) / engine_under_law(engine_name).law;
        fs::remove_all(ro.work_dir);
        counter.start(fmt::format("{} N = {} repeat {}/{}", label, n, rep + 1, o.repeats));
        const auto res = engine->run(run_case, state, ro.work_dir / "unused.h5", ro);
        if (o.verbose) print_engine_log(res.log);
        if (res.timing.steps <= 0 || res.timing.loop_seconds <= 0)
          throw EngineError(fmt::format("Engine '{}' reported no loop timing for N = {}.", engine_name, n));
        p.steps = res.timing.steps;
        p.loop_seconds.push_back(res.timing.loop_seconds);
        p.startup_seconds.push_back(res.timing.startup_seconds);
        counter.done(fmt::format("{:<9} N = {:>7}  repeat {}/{}: {} steps in {:.3f} s ({:.3g} particle-steps/s)",
                                 label, n, rep + 1, o.repeats, res.timing.steps, res.timing.loop_seconds,
                                 static_cast<double>(n * res.timing.steps) / res.timing.loop_seconds));
      }
    }
    for (BenchPoint& p : points) {
      p.median_loop_seconds = median(p.loop_seconds);
      p.particle_steps_per_second = static_cast<double>(p.n * p.steps) / p.median_loop_seconds;
      const auto [lo, hi] = std::minmax_element(p.loop_seconds.begin(), p.loop_seconds.end());
      p.spread = (*hi - *lo) / p.median_loop_seconds;
      r.points.push_back(p);
    }
  }
  counter.finish();
  summarise(r);
  return r;
}

nlohmann::json to_json(const BenchResult& r) {
  nlohmann::json results = nlohmann::json::array();
  for (const auto& p : r.points)
    results.push_back({{"engine", p.engine}, {"threads", p.threads}, {"n", p.n}, {"steps", p.steps},
                       {"loop_seconds", p.loop_seconds}, {"startup_seconds", p.startup_seconds},
                       {"median_loop_seconds", p.median_loop_seconds},
                       {"particle_steps_per_second", p.particle_steps_per_second},
                       {"spread", p.spread}, {"ratio_to_reference", p.ratio_to_reference}});
  nlohmann::json exps = nlohmann::json::object();
  for (const auto& [e, v] : r.exponents) exps[e] = {{"value", v.first}, {"stderr", v.second}};
  return {{"schema", "dembench-bench"}, {"schema_version", {1, 1}}, {"environment", r.environment},
          {"results", results}, {"exponents", exps}};
}

BenchResult bench_from_json(const nlohmann::json& j, const std::string& label) {
  const auto version = j.value("schema_version", nlohmann::json::array());
  if (j.value("schema", "") != "dembench-bench" ||
      (version != nlohmann::json({1, 0}) && version != nlohmann::json({1, 1})))
    throw SchemaError(fmt::format("{}: not a dembench-bench 1.0 or 1.1 file.", label));
  BenchResult r;
  try {
    r.environment = j.at("environment");
    for (const auto& x : j.at("results")) {
      BenchPoint p;
      p.engine = x.at("engine").get<std::string>();
      p.threads = x.value("threads", 1);  // 1.0 files: one thread
      p.n = x.at("n").get<long long>();
      p.steps = x.at("steps").get<long long>();
      p.loop_seconds = x.at("loop_seconds").get<std::vector<double>>();
      p.startup_seconds = x.at("startup_seconds").get<std::vector<double>>();
      p.median_loop_seconds = x.at("median_loop_seconds").get<double>();
      p.particle_steps_per_second = x.at("particle_steps_per_second").get<double>();
      p.spread = x.at("spread").get<double>();
      r.points.push_back(p);
    }
  } catch (const nlohmann::json::exception& e) {
    throw SchemaError(fmt::format("{}: {}", label, e.what()));
  }
  summarise(r);
  return r;
}

std::string format_bench_table(const BenchResult& r) {
  std::string out = fmt::format("{:<14} {:>8} {:>7} {:>12} {:>16} {:>8} {:>10} {:>10}\n", "engine", "N",
                                "steps", "loop (s)", "particle-steps/s", "spread", "vs ref", "startup(s)");
  for (const auto& p : r.points)
    out += fmt::format("{:<14} {:>8} {:>7} {:>12.4f} {:>16.4g} {:>7.0f}% {:>10.3f} {:>10.2f}\n", p.engine,
                       p.n, p.steps, p.median_loop_seconds, p.particle_steps_per_second,
                       100.0 * p.spread, p.ratio_to_reference,
                       p.startup_seconds.empty() ? 0.0 : median(p.startup_seconds));
  for (const auto& [e, v] : r.exponents)
    out += fmt::format("cost per step ~ N^{:.3f} (+/- {:.3f}) for {}\n", v.first, v.second, e);
  return out;
}

namespace {
// A ratio's baseline: one number for every N, or {"N": ratio, ...}, whose
// entry nearest in log N applies (the lead changes with N, bench/README.md).
double baseline_ratio_at(const nlohmann::json& value, long long n) {
  if (value.is_number()) return value.get<double>();
  double best = 0.0, distance = std::numeric_limits<double>::infinity();
  for (const auto& [key, ratio] : value.items()) {
    const double d = std::abs(std::log(std::stod(key)) - std::log(static_cast<double>(n)));
    if (d < distance) {
      distance = d;
      best = ratio.get<double>();
    }
  }
  return best;
}

std::vector<std::string> baseline_failures(const BenchResult& r, const nlohmann::json& b) {
  std::vector<std::string> failures;
  // max_exponent: one bound for every engine, or {engine: bound} (others unbounded).
  const auto& limits = b.contains("max_exponent") ? b["max_exponent"] : nlohmann::json(1.2);
  for (const auto& [e, v] : r.exponents) {
    if (limits.is_object() && !limits.contains(e)) continue;
    const double bound = limits.is_object() ? limits[e].get<double>() : limits.get<double>();
    if (v.first > bound)
      failures.push_back(fmt::format("{}: cost per step grows as N^{:.3f}, above the bound {:.3f}.", e, v.first, bound));
  }
  // Throughput ratios "A_over_B": engine A's over engine B's in the same run,
  // the engines named by the baseline file.
  for (const auto& [key, value] : b.items()) {
    const auto at = key.find("_over_");
    if (at == std::string::npos || !(value.is_number() || value.is_object())) continue;
    const std::string num = key.substr(0, at), den = key.substr(at + 6);
    const double tol = b.value("tolerance_fraction", 0.3);
    std::map<long long, double> top, bottom;
    for (const auto& p : r.points) {
      if (p.engine == num) top[p.n] = p.particle_steps_per_second;
      if (p.engine == den) bottom[p.n] = p.particle_steps_per_second;
    }
    for (const auto& [n, v] : top) {
      if (bottom.count(n) == 0) continue;
      const double ratio = v / bottom[n];
      const double base = baseline_ratio_at(value, n);
      if (ratio < (1.0 - tol) * base)
        failures.push_back(fmt::format("N = {}: {} runs {:.2f}x {}, more than {:.0f}% below the baseline's {:.2f}x.",
                                       n, num, ratio, den, 100.0 * tol, base));
    }
  }
  return failures;
}
}  // namespace

std::vector<std::string> check_against_baseline(const BenchResult& r, const nlohmann::json& b,
                                                const std::string& label) {
  if (!b.is_object()) throw SchemaError(fmt::format("{}: a bench baseline is a JSON object.", label));
  try {
    return baseline_failures(r, b);
  } catch (const nlohmann::json::exception& e) {
    throw SchemaError(fmt::format("{}: not a valid bench baseline ({}); see bench/README.md.", label, e.what()));
  } catch (const std::logic_error&) {  // std::stod of a key that is not a number
    throw SchemaError(fmt::format("{}: a ratio given per size must be keyed by particle counts, "
                                  "e.g. {{\"1000\": 4.5}}; see bench/README.md.", label));
  }
}

}  // namespace dembench::cli
