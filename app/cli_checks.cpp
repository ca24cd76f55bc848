#include "cli_checks.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>

namespace dembench::cli {
namespace fs = std::filesystem;

namespace {

// The number in `s`, or why it is not one.
bool parse_number(const std::string& s, double& v, std::string& why) {
  try {
    std::size_t used = 0;
    v = std::stod(s, &used);
    if (used != s.size()) throw std::invalid_argument("trailing characters");
  } catch (const std::exception&) {
    why = fmt::format("'{}' is not a number", s);
    return false;
  }
  if (!std::isfinite(v)) {
    why = fmt::format("'{}' is not a finite number", s);
    return false;
  }
  return true;
}

// What is wrong with `p` as a file to read, or empty.
std::string file_problem(const fs::path& p, bool want_folder) {
  std::error_code ec;
  const auto st = fs::status(p, ec);
  if (ec && ec.value() == ELOOP) return fmt::format("{} is a symbolic link loop", p.string());
  if (ec && ec.value() != ENOENT && ec.value() != ENOTDIR)
    return fmt::format("{} cannot be examined: {}", p.string(), ec.message());
  if (!fs::exists(st)) {
    std::error_code lec;
    if (fs::is_symlink(fs::symlink_status(p, lec)))
      return fmt::format("{} is a symbolic link to nothing (dangling)", p.string());
    return fmt::format("{}: no such {}", p.string(), want_folder ? "folder" : "file");
  }
  if (want_folder && !fs::is_directory(st)) return fmt::format("{} is not a folder", p.string());
  if (!want_folder && fs::is_directory(st)) return fmt::format("{} is a folder, not a file", p.string());
  if (!want_folder && !fs::is_regular_file(st))
    return fmt::format("{} is not a regular file (a device, FIFO or socket)", p.string());
  if (::access(p.c_str(), R_OK) != 0) return fmt::format("{} cannot be read: {}", p.string(), std::strerror(errno));
  return {};
}

}  // namespace

CLI::Validator positive() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        double v = 0.0;
        std::string why;
        if (!parse_number(s, v, why)) return why;
        return v > 0.0 ? std::string{} : fmt::format("must be greater than 0, not {}", s);
      },
      "> 0", "POSITIVE");
}

CLI::Validator non_negative() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        double v = 0.0;
        std::string why;
        if (!parse_number(s, v, why)) return why;
        return v >= 0.0 ? std::string{} : fmt::format("must be 0 or more, not {}", s);
      },
      ">= 0", "NONNEGATIVE");
}

CLI::Validator integer_in(long long lo, long long hi) {
  return CLI::Validator(
      [lo, hi](std::string& s) -> std::string {
        double v = 0.0;
        std::string why;
        if (!parse_number(s, v, why)) return why;
        if (v < static_cast<double>(lo) || v > static_cast<double>(hi) || std::floor(v) != v)
          return fmt::format("must be a whole number from {} to {}, not {}", lo, hi, s);
        return {};
      },
      fmt::format("{}..{}", lo, hi), "INTEGER_IN");
}

CLI::Validator existing_file() {
  return CLI::Validator([](std::string& s) { return file_problem(s, false); }, "FILE", "EXISTING_FILE");
}

CLI::Validator existing_folder() {
  return CLI::Validator([](std::string& s) { return file_problem(s, true); }, "DIR", "EXISTING_FOLDER");
}

CLI::Validator output_folder() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        if (s.empty()) return "the folder name is empty";
        std::error_code ec;
        const auto st = fs::status(s, ec);
        if (ec && ec.value() == ELOOP) return fmt::format("{} is a symbolic link loop", s);
        if (fs::exists(st) && !fs::is_directory(st)) return fmt::format("{} exists and is not a folder", s);
        return {};
      },
      "DIR", "OUTPUT_FOLDER");
}

}  // namespace dembench::cli
