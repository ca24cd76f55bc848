#pragma once
// `--verbose`: an engine's own output. The adapters send it to a log file
// in the run's work folder (common/src/subprocess.cpp), so no command shows
// it unless asked; this copies that file to stdout.
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace dembench::cli {

inline void print_engine_log(const std::filesystem::path& log) {
  if (log.empty()) return;
  std::ifstream in(log, std::ios::binary);
  if (!in) {
    fmt::print("(no engine log at {})\n", log.string());
    return;
  }
  std::fflush(stdout);
  std::cout << "--- engine log " << log.string() << " ---\n" << in.rdbuf();
  std::cout << "--- end of " << log.string() << " ---\n" << std::flush;
}

}  // namespace dembench::cli
