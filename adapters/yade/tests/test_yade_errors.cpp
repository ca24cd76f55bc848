// Failures surface as EngineErrors a user can act on: a missing YADE names the
// Debian package; a Python exception in the generated script comes with its
// traceback; a timeout names the log.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "collision_support.hpp"
#include "dembench/engine.hpp"
#include "dembench/error.hpp"

namespace {

namespace fs = std::filesystem;

// Sets an environment variable for one scope and restores it afterwards.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_) ::setenv(name_, old_->c_str(), 1);
    else ::unsetenv(name_);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

class YadeErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("dembench_yade_errors_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  dembench::EngineError run_expecting_error(const dembench::RunOptions& o) {
    const auto c = dembench::yade_test::collision_case({});
    try {
      dembench::make_engine("yade")->run(c, dembench::make_collision_state(c), dir_ / "t.h5", o);
    } catch (const dembench::EngineError& e) {
      return e;
    }
    ADD_FAILURE() << "the run did not fail";
    return dembench::EngineError("no error");
  }

  fs::path dir_;
};

TEST_F(YadeErrors, MissingYadeNamesTheDebianPackage) {
  const ScopedEnv module("DEMBENCH_YADE_PY", (dir_ / "no-such-folder").string());
  const ScopedEnv path("PATH", (dir_ / "empty-path").string());
  const auto a = dembench::make_engine("yade")->probe();
  EXPECT_FALSE(a.found);
  EXPECT_FALSE(a.runnable);
  EXPECT_EQ(a.debian_package, "yade");
  dembench::RunOptions o;
  o.work_dir = dir_ / "run";
  const auto e = run_expecting_error(o);
  EXPECT_NE(std::string(e.what()).find("yade not found"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("Debian package yade"), std::string::npos) << e.what();
}

// A yade module that raises on import stands in for any failure inside the
// generated script: the error carries the Python traceback and the log.
TEST_F(YadeErrors, PythonExceptionComesWithItsTraceback) {
  const auto fake = dir_ / "fake-py";
  fs::create_directories(fake / "yade");
  std::ofstream(fake / "yade" / "__init__.py") << "raise ImportError('dembench test: this yade is broken')\n";
  const ScopedEnv module("DEMBENCH_YADE_PY", fake.string());
  dembench::RunOptions o;
  o.work_dir = dir_ / "run";
  const auto e = run_expecting_error(o);
  const std::string what = e.what();
  EXPECT_NE(what.find("raised a Python exception"), std::string::npos) << what;
  EXPECT_NE(what.find("Traceback (most recent call last)"), std::string::npos) << what;
  EXPECT_NE(what.find("dembench test: this yade is broken"), std::string::npos) << what;
  EXPECT_EQ(e.log_path(), (dir_ / "run" / "yade.log").string());
  EXPECT_TRUE(fs::exists(e.log_path()));
}

TEST_F(YadeErrors, TimeoutNamesTheLog) {
  dembench::RunOptions o;
  o.work_dir = dir_ / "run";
  o.timeout = std::chrono::seconds(1);  // YADE's import alone takes longer
  const auto e = run_expecting_error(o);
  const std::string what = e.what();
  EXPECT_NE(what.find("timeout of 1 s"), std::string::npos) << what;
  EXPECT_NE(what.find("yade.log"), std::string::npos) << what;
}

// `dembench run -o out.h5` passes a relative work folder (out.work); YADE
// runs inside it, which once made it look for its driver script one level
// too deep.
TEST_F(YadeErrors, RelativeWorkFolderRuns) {
  const fs::path old = fs::current_path();
  fs::current_path(dir_);
  dembench::RunOptions o;
  o.work_dir = "relative.work";
  const auto c = dembench::yade_test::collision_case({});
  std::string error;
  try {
    dembench::make_engine("yade")->run(c, dembench::make_collision_state(c), "t.h5", o);
  } catch (const std::exception& e) {
    error = e.what();
  }
  fs::current_path(old);
  EXPECT_TRUE(error.empty()) << error;
  EXPECT_TRUE(fs::exists(dir_ / "t.h5"));
}

}  // namespace
