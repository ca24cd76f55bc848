#pragma once
// `dembench bench` (design §10): the same shared state replicated to several N,
// every engine at the same dt and skin with output off, loop time from each
// engine's own timer, repeated; particle-steps/s, ratios to reference_dem and
// the exponent of cost per step against N. The JSON it writes is documented
// in bench/README.md (schema "dembench-bench" 1.1).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dembench/trajectory.hpp"

namespace dembench::cli {

struct BenchOptions {
  std::vector<std::string> engines;
  std::vector<long long> sizes{1000, 4000, 16000, 64000};
  long long steps = 2000;
  int repeats = 3;
  // Thread counts, each a row per engine that can use it ("ENGINE@Nt" for
  // N > 1, whose ratio to reference is then the speed-up over one thread).
  std::vector<int> threads{1};
  int ranks = 1;
  std::filesystem::path case_file;   // the tile: its state is replicated in x and z
  std::filesystem::path state_file;  // the tile's prepared state; empty: prepare it
  std::filesystem::path work_dir;
  int timeout_seconds = 1800;
  bool verbose = false;  // print each run's engine log (engine_log.hpp)
};

struct BenchPoint {
  std::string engine;  // the row's label: ENGINE[:LAW][@Nt]
  int threads = 1;
  long long n = 0;
  long long steps = 0;
  std::vector<double> loop_seconds;     // one per repeat
  std::vector<double> startup_seconds;
  double median_loop_seconds = 0.0;
  double particle_steps_per_second = 0.0;  // n * steps / median loop time
  double spread = 0.0;                     // (max - min) / median of the loop times
  double ratio_to_reference = 0.0;         // this / reference at the same n; 0 if none
};

struct BenchResult {
  nlohmann::json environment;  // machine, compiler, revision, threads, ranks
  std::vector<BenchPoint> points;
  std::map<std::string, std::pair<double, double>> exponents;  // engine -> (slope, std. error)
};

// Tiles a state kx by kz times in x and z (ids renumbered, box enlarged).
State replicate_state(const State& tile, int kx, int kz);

BenchResult run_bench(const BenchOptions& options);

// Fills ratios and exponents from the points (used after running and after reading).
void summarise(BenchResult& r);

nlohmann::json to_json(const BenchResult& r);
BenchResult bench_from_json(const nlohmann::json& j, const std::string& label);
std::string format_bench_table(const BenchResult& r);

// The CI scaling check: returns the failures (empty: passed).
// `label` names the baseline in errors: a value of the wrong type is a
// SchemaError naming the file, not a JSON library message.
std::vector<std::string> check_against_baseline(const BenchResult& r, const nlohmann::json& baseline,
                                                const std::string& label);

}  // namespace dembench::cli
