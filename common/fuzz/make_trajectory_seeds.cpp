// Writes the trajectory fuzzers' seed corpus into the directory given: a few
// small valid files (no frames; frames without contacts; frames with
// contacts; interval-mean wall forces) built by the real writer, so that
// the seeds follow the schema as it is today.
#include <cstdio>
#include <exception>
#include <filesystem>

#include "dembench/case.hpp"
#include "dembench/trajectory.hpp"
#include "trajectory_sample.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT_DIR\n", argv[0]);
    return 2;
  }
  try {
    const std::filesystem::path out = argv[1];
    std::filesystem::create_directories(out);
    const auto c = dembench::load_case(std::filesystem::path(DEMBENCH_SOURCE_DIR) / "cases/shear_quick.toml");
    using dembench::fuzz::sample_trajectory;
    dembench::write_trajectory(out / "empty.h5", sample_trajectory(c, 0, false));
    dembench::write_trajectory(out / "frames.h5", sample_trajectory(c, 3, false));
    dembench::write_trajectory(out / "contacts.h5", sample_trajectory(c, 2, true));
    auto t = sample_trajectory(c, 1, true);
    t.header.wall_force_sampling = dembench::WallForceSampling::interval_mean;
    dembench::write_trajectory(out / "interval_mean.h5", t);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_trajectory_seeds: %s\n", e.what());
    return 1;
  }
  return 0;
}
