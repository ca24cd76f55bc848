#pragma once
// What every dembench fuzz target shares: the rule that a dembench::Error is
// the reader refusing bad input (the expected outcome) while anything else
// escaping is a finding, and scratch files for readers that take a path.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <typeinfo>

#include <unistd.h>

#include "dembench/error.hpp"

namespace dembench::fuzz {

// Runs f; a dembench::Error is swallowed, any other std::exception aborts
// with its type and message so libFuzzer saves the input as a crash (an
// escaping std::bad_alloc or std::out_of_range is a missing check).
template <class F>
void expect_only_dembench_errors(F&& f) {
  try {
    f();
  } catch (const dembench::Error&) {
    // The reader refused the input with a message: what it is for.
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dembench fuzz finding: %s escaped: %s\n", typeid(e).name(), e.what());
    std::abort();
  }
}

// A directory of this process's own under TMPDIR, so that two fuzzers
// running at once never share files. libFuzzer ends without exit handlers,
// so scripts/fuzz.sh points TMPDIR at a tree it removes itself.
inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    auto d = std::filesystem::path(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") /
             ("dembench-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline void write_bytes(const std::filesystem::path& file, std::string_view bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    std::fprintf(stderr, "dembench fuzz: cannot write %s\n", file.c_str());
    std::abort();
  }
}

}  // namespace dembench::fuzz
