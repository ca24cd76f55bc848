// Hostile input to the extractor (issue #17 items 4 and 11): options that
// would divide by zero, allocate without bound or turn the window around,
// and trajectories the extractor cannot measure. Each is refused with an
// Error naming the option or what the trajectory lacks.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "dembench/case.hpp"
#include "dembench/error.hpp"
#include "dembench/trajectory.hpp"
#include "dembench/validation/observables.hpp"
#include "synthetic.hpp"

namespace dv = dembench::validation;
using dv::testing::SyntheticShear;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

SyntheticShear small() {
  SyntheticShear s;
  s.frames = 30;
  return s;
}

// The message of the dembench::Error that `f` throws; empty when it throws none.
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const dembench::Error& e) {
    return e.what();
  }
  return "";
}

std::string extract_error(const dv::ExtractOptions& o, const SyntheticShear& s = small()) {
  return error_of([&] {
    (void)dv::extract(dv::testing::make_shear_trajectory(s), dv::testing::info_for(s), o);
  });
}

std::string extract_error(const dembench::Trajectory& t, const SyntheticShear& s = small()) {
  return error_of([&] { (void)dv::extract(t, dv::testing::info_for(s), {}); });
}

#define EXPECT_MENTIONS(msg, what) \
  EXPECT_NE((msg).find(what), std::string::npos) << "no '" << (what) << "' in: " << (msg)

// The trajectory without the particles of one kind.
dembench::Trajectory without(const dembench::Trajectory& t, dembench::ParticleKind kind) {
  dembench::Trajectory out = t;
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < t.particles.size(); ++i)
    if (t.particles.kind[i] != kind) keep.push_back(i);
  const auto pick = [&keep](auto& v) {
    std::remove_reference_t<decltype(v)> kept;
    for (auto i : keep) kept.push_back(v[i]);
    v = std::move(kept);
  };
  auto& p = out.particles;
  pick(p.id);
  pick(p.kind);
  pick(p.radius);
  pick(p.density);
  pick(p.material);
  for (auto& f : out.frames) {
    pick(f.position);
    pick(f.velocity);
    pick(f.angular_velocity);
  }
  return out;
}

}  // namespace

TEST(ExtractHostile, BinWidthMustBeFiniteAndPositive) {
  for (const double w : {0.0, -1.0, kNaN, kInf}) {
    dv::ExtractOptions o;
    o.bin_width_d = w;
    EXPECT_MENTIONS(extract_error(o), "--bin-width");
  }
}

// 1e-9 d is a width that would ask for ~1e10 bins a frame (std::bad_alloc).
TEST(ExtractHostile, NumberOfBinsIsBounded) {
  dv::ExtractOptions o;
  o.bin_width_d = 1e-9;
  const auto msg = extract_error(o);
  EXPECT_MENTIONS(msg, "--bin-width");
  EXPECT_MENTIONS(msg, "more than the 100000 allowed");
  // A sane width with a diameter that does not fit the box gives as many.
  const SyntheticShear s = small();
  auto info = dv::testing::info_for(s);
  info.diameter = 1e-7;
  const auto tiny = error_of([&] { (void)dv::extract(dv::testing::make_shear_trajectory(s), info, {}); });
  EXPECT_MENTIONS(tiny, "more than the 100000 allowed");
}

TEST(ExtractHostile, WallExclusionMustBeFiniteAndNotNegative) {
  for (const double x : {-5.0, kNaN, kInf}) {
    dv::ExtractOptions o;
    o.wall_exclusion_d = x;
    EXPECT_MENTIONS(extract_error(o), "--wall-exclusion");
  }
}

TEST(ExtractHostile, WallExclusionMustLeaveACentralRegion) {
  dv::ExtractOptions o;
  o.wall_exclusion_d = 7.5;  // of a 15 d bed: nothing left between the walls
  const auto msg = extract_error(o);
  EXPECT_MENTIONS(msg, "--wall-exclusion");
  EXPECT_MENTIONS(msg, "thinner than one diameter");
}

TEST(ExtractHostile, WindowTimesMustBeFiniteAndOrdered) {
  dv::ExtractOptions nan_start;
  nan_start.t_start = kNaN;
  EXPECT_MENTIONS(extract_error(nan_start), "--t-start");
  dv::ExtractOptions inf_end;
  inf_end.t_end = kInf;
  EXPECT_MENTIONS(extract_error(inf_end), "--t-end");
  dv::ExtractOptions reversed;
  reversed.t_start = 0.1;
  reversed.t_end = 0.05;
  const auto msg = extract_error(reversed);
  EXPECT_MENTIONS(msg, "--t-end");
  EXPECT_MENTIONS(msg, "later than --t-start");
}

TEST(ExtractHostile, LibraryOptionsAreChecked) {
  dv::ExtractOptions sigma;
  sigma.stationarity_sigma = 0.0;
  EXPECT_MENTIONS(extract_error(sigma), "stationarity_sigma");
  dv::ExtractOptions tolerance;
  tolerance.health_pressure_tolerance = kNaN;
  EXPECT_MENTIONS(extract_error(tolerance), "health_pressure_tolerance");
  dv::ExtractOptions half;
  half.local_half_width_d = -1.0;
  EXPECT_MENTIONS(extract_error(half), "local_half_width_d");
  EXPECT_NO_THROW(dv::validate_options({}));
}

TEST(ExtractHostile, TrajectoryWithoutBottomWallIsRefused) {
  const auto t = without(dv::testing::make_shear_trajectory(small()), dembench::ParticleKind::wall_bottom);
  EXPECT_MENTIONS(extract_error(t), "no bottom wall particles");
}

TEST(ExtractHostile, FramesOutOfTimeOrderAreRefused) {
  auto reversed = dv::testing::make_shear_trajectory(small());
  std::reverse(reversed.frames.begin(), reversed.frames.end());
  EXPECT_MENTIONS(extract_error(reversed), "frame times must be finite and increase");
  auto nan_time = dv::testing::make_shear_trajectory(small());
  nan_time.frames[3].time = kNaN;
  EXPECT_MENTIONS(extract_error(nan_time), "frame times must be finite and increase");
  auto walls = dv::testing::make_shear_trajectory(small());
  std::reverse(walls.walls.begin(), walls.walls.end());
  EXPECT_MENTIONS(extract_error(walls), "wall sample times");
}

TEST(ExtractHostile, NonPositiveRadiusIsRefused) {
  for (const double r : {0.0, -0.0045, kNaN}) {
    auto t = dv::testing::make_shear_trajectory(small());
    t.particles.radius[5] = r;
    EXPECT_MENTIONS(extract_error(t), "particle 5 has radius");
  }
}

// Through the file and its case text, as `dembench extract` reads them.
class ExtractHostileFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(DEMBENCH_BINARY_DIR) /
           ("validation_test_tmp_hostile_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    c_ = dembench::load_case(std::filesystem::path(DEMBENCH_SOURCE_DIR) / "cases" / "shear_quick.toml");
    s_.t0 = dembench::derive(c_).preshear_time - 0.2;
    s_.rho_heavy = 7900.0;
    s_.frames = 80;
    s_.frame_dt = 0.01;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  [[nodiscard]] dembench::Trajectory trajectory() const {
    auto t = dv::testing::make_shear_trajectory(s_);
    t.header.case_text = c_.source_text;
    t.header.case_name = c_.name;
    t.header.case_sha256 = c_.sha256();
    return t;
  }
  // What `dembench extract` does with the file: read, run_info, extract.
  [[nodiscard]] std::string extract_file_error(const dembench::Trajectory& t,
                                               const std::string& name) const {
    const auto file = dir_ / name;
    dembench::write_trajectory(file, t);
    return error_of([&] {
      const auto back = dembench::read_trajectory(file);
      auto info = dv::run_info(back);
      info.source = file.string();
      (void)dv::extract(back, info, {});
    });
  }

  std::filesystem::path dir_;
  dembench::Case c_;
  SyntheticShear s_;
};

TEST_F(ExtractHostileFile, GoodFileIsMeasured) {
  EXPECT_EQ(extract_file_error(trajectory(), "good.h5"), "");
}

TEST_F(ExtractHostileFile, EachHostileFileIsRefused) {
  auto reversed = trajectory();
  std::reverse(reversed.frames.begin(), reversed.frames.end());
  EXPECT_MENTIONS(extract_file_error(reversed, "reversed.h5"), "/frames/time");
  auto zero = trajectory();
  std::fill(zero.particles.radius.begin(), zero.particles.radius.end(), 0.0);
  EXPECT_MENTIONS(extract_file_error(zero, "zero_radius.h5"), "/particles/radius");
  auto negative = trajectory();
  for (auto& r : negative.particles.radius) r = -r;
  EXPECT_MENTIONS(extract_file_error(negative, "negative_radius.h5"), "/particles/radius");
  const auto bottomless = without(trajectory(), dembench::ParticleKind::wall_bottom);
  EXPECT_MENTIONS(extract_file_error(bottomless, "no_bottom.h5"), "no bottom wall particles");
  auto digest = trajectory();
  digest.header.case_sha256 = std::string(64, 'f');
  const auto msg = extract_file_error(digest, "digest.h5");
  EXPECT_MENTIONS(msg, c_.sha256());
  EXPECT_MENTIONS(msg, std::string(64, 'f'));
}
