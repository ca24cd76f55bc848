// The streaming extractor (issue #18, part 4): extract_file() reads a few
// frames at a time and must give the observables of the whole-file path,
// extract(read_trajectory(file)), bit for bit: compared here as the
// observables JSON (17 significant digits, so equal text is equal doubles),
// for chunk sizes that cut the frames at every kind of boundary.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "dembench/case.hpp"
#include "dembench/error.hpp"
#include "dembench/trajectory.hpp"
#include "dembench/validation/extract_stream.hpp"
#include "dembench/validation/observables.hpp"
#include "synthetic.hpp"

namespace dv = dembench::validation;
using dv::testing::SyntheticShear;

namespace {

class ExtractStream : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(DEMBENCH_BINARY_DIR) /
           ("validation_test_tmp_stream_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    c_ = dembench::load_case(std::filesystem::path(DEMBENCH_SOURCE_DIR) / "cases" / "shear_quick.toml");
    s_.t0 = dembench::derive(c_).preshear_time - 0.2;  // 20 frames of pre-shear
    s_.rho_heavy = 7900.0;
    s_.frames = 90;
    s_.frame_dt = 0.01;
    s_.contacts = true;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // A synthetic run written with the case's text, as an engine writes it.
  std::filesystem::path write(const SyntheticShear& s, const std::string& name) const {
    auto t = dv::testing::make_shear_trajectory(s);
    t.header.case_text = c_.source_text;
    t.header.case_name = c_.name;
    t.header.case_sha256 = c_.sha256();
    const auto file = dir_ / name;
    dembench::write_trajectory(file, t);
    return file;
  }

  // What `dembench extract` did before it streamed.
  static std::string whole_file(const std::filesystem::path& file, const dv::ExtractOptions& o) {
    const auto t = dembench::read_trajectory(file);
    auto info = dv::run_info(t);
    info.source = file.string();
    return dv::to_json(dv::extract(t, info, o)).dump(1);
  }

  static void expect_identical(const std::filesystem::path& file, const dv::ExtractOptions& o) {
    const std::string want = whole_file(file, o);
    for (const std::size_t chunk : {std::size_t{1}, std::size_t{3}, dv::kExtractChunkFrames,
                                    std::size_t{1000}})
      EXPECT_EQ(dv::to_json(dv::extract_file(file, o, chunk)).dump(1), want)
          << file.filename() << " read " << chunk << " frame(s) at a time";
  }

  std::filesystem::path dir_;
  dembench::Case c_;
  SyntheticShear s_;
};

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const dembench::Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_F(ExtractStream, SameObservablesAsTheWholeFileBitForBit) {
  const auto file = write(s_, "contacts.h5");
  expect_identical(file, {});
  dv::ExtractOptions no_test;
  no_test.stationarity_test = false;
  expect_identical(file, no_test);
  // A window that ends before the file does: the frames after it are not read.
  dv::ExtractOptions window;
  window.t_start = s_.t0 + 0.255;
  window.t_end = s_.t0 + 0.705;
  expect_identical(file, window);
}

TEST_F(ExtractStream, SameObservablesWithoutContactsOrWithAStoppedWindow) {
  auto s = s_;
  s.contacts = false;
  expect_identical(write(s, "no_contacts.h5"), {});
  // Intruders that reach the bottom wall end the window mid-file.
  auto sinking = s_;
  sinking.sink_speed = 0.15;
  sinking.sink_spread = 0.0;
  const auto file = write(sinking, "sinking.h5");
  expect_identical(file, {});
  EXPECT_EQ(dv::extract_file(file).window.end_reason, "intruder near bottom wall");
}

TEST_F(ExtractStream, HostileFilesAreRefusedAsByTheWholeFilePath) {
  auto t = dv::testing::make_shear_trajectory(s_);
  t.header.case_text = c_.source_text;
  t.header.case_sha256 = std::string(64, 'f');
  const auto digest = dir_ / "digest.h5";
  dembench::write_trajectory(digest, t);
  const std::string msg = error_of([&] { (void)dv::extract_file(digest); });
  EXPECT_NE(msg.find(std::string(64, 'f')), std::string::npos) << msg;
  dv::ExtractOptions bad;
  bad.bin_width_d = 0.0;
  EXPECT_NE(error_of([&] { (void)dv::extract_file(write(s_, "good.h5"), bad); }).find("--bin-width"),
            std::string::npos);
  EXPECT_NE(error_of([&] { (void)dv::extract_file(dir_ / "absent.h5"); }).find("no such file"),
            std::string::npos);
}

// The reader's range reads are the single-frame reads, frame by frame.
TEST_F(ExtractStream, RangeReadsEqualSingleFrameReads) {
  const dembench::TrajectoryReader r(write(s_, "ranges.h5"));
  const auto frames = r.frames(5, 7);
  const auto contacts = r.contacts(5, 7);
  ASSERT_EQ(frames.size(), 7u);
  ASSERT_EQ(contacts.size(), 7u);
  for (std::size_t j = 0; j < 7; ++j) {
    const auto f = r.frame(5 + j);
    EXPECT_EQ(frames[j].time, f.time);
    EXPECT_EQ(frames[j].position, f.position);
    EXPECT_EQ(frames[j].velocity, f.velocity);
    EXPECT_EQ(frames[j].angular_velocity, f.angular_velocity);
    const auto c = r.contacts(5 + j);
    EXPECT_EQ(contacts[j].pair, c.pair);
    EXPECT_EQ(contacts[j].overlap, c.overlap);
    EXPECT_EQ(contacts[j].force_normal, c.force_normal);
    EXPECT_EQ(r.contact_count(5 + j), c.size());
  }
  EXPECT_TRUE(r.frames(r.frame_count(), 0).empty());
  EXPECT_THROW((void)r.frames(r.frame_count() - 2, 3), dembench::SchemaError);
  EXPECT_THROW((void)r.contacts(r.frame_count(), 1), dembench::SchemaError);
}
