// Result files that never destroy anything but an older result
// (output_file.hpp).
#include "dembench/output_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

#include "dembench/error.hpp"

namespace dembench {
namespace fs = std::filesystem;

namespace {

// Why `p` (which exists, or is a dangling or looping link) cannot be
// replaced by a regular file; empty when it can.
std::string unreplaceable_reason(const fs::path& p) {
  std::error_code ec;
  const auto st = fs::status(p, ec);
  if (ec) {
    if (ec.value() == ELOOP) return "is a symbolic link loop";
    if (ec.value() == ENOENT || ec.value() == ENOTDIR) return {};
    return fmt::format("cannot be examined ({})", ec.message());
  }
  if (fs::is_directory(st)) return "is a folder, not a file; name a file inside it";
  if (fs::exists(st) && !fs::is_regular_file(st))
    return "exists and is not a regular file (a device, FIFO or socket); dembench only ever replaces regular files";
  return {};
}

// The nearest existing folder on the way to `out`, or why there is none.
std::string parent_problem(const fs::path& out) {
  fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  std::error_code ec;
  while (!dir.empty() && !fs::exists(dir, ec)) {
    if (ec && ec.value() == ELOOP) return fmt::format("its folder {} is a symbolic link loop", dir.string());
    const fs::path up = dir.parent_path();
    if (up == dir) break;
    dir = up;
  }
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir, ec)) return fmt::format("{} is on its way but is not a folder", dir.string());
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    return fmt::format("its folder {} cannot be written ({})", dir.string(), std::strerror(errno));
  return {};
}

// `p` with its links resolved as far as it exists and `.`/`..` folded, so
// "sub/../x" names x even while sub does not exist yet (the writer creates
// it); `p` itself when it cannot be resolved.
fs::path resolved(const fs::path& p) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? p : r;
}

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec) && !ec) return true;
  return resolved(a) == resolved(b);
}

}  // namespace

void check_output_path(const fs::path& out, const std::vector<fs::path>& inputs, std::string_view what) {
  if (out.empty()) throw Error(fmt::format("{}: the output path is empty; name a file.", what));
  if (out.filename().empty() || out.filename() == "." || out.filename() == "..")
    throw Error(fmt::format("{}: {} names a folder, not a file; name a file inside it.", what, out.string()));
  if (const auto why = unreplaceable_reason(out); !why.empty())
    throw Error(fmt::format("{}: {} {}.", what, out.string(), why));
  if (const auto why = unreplaceable_reason(resolved(out)); !why.empty())
    throw Error(fmt::format("{}: {} (that is, {}) {}.", what, out.string(), resolved(out).string(), why));
  if (const auto why = parent_problem(out); !why.empty())
    throw Error(fmt::format("{}: {} cannot be written: {}.", what, out.string(), why));
  for (const auto& in : inputs)
    if (!in.empty() && same_file(in, out))
      throw Error(fmt::format("{}: {} is also an input of this command ({}); writing it would destroy that "
                              "input. Name another output.",
                              what, out.string(), in.string()));
}

fs::path create_partial_file(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(fmt::format("Cannot create the folder {} for {}: {}.", dir.string(), target.string(), ec.message()));
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const fs::path p = dir / fmt::format("{}.{}-{}.partial", target.filename().string(), ::getpid(), counter++);
    const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd >= 0) {
      ::close(fd);
      return p;
    }
    if (errno != EEXIST)
      throw Error(fmt::format("Cannot create {} (the temporary file of {}): {}.", p.string(), target.string(),
                              std::strerror(errno)));
  }
  throw Error(fmt::format("Cannot find a free temporary name for {} in {}.", target.string(), dir.string()));
}

void commit_partial_file(const fs::path& partial, const fs::path& target) {
  std::error_code ec;
  if (const auto why = unreplaceable_reason(target); !why.empty()) {
    fs::remove(partial, ec);
    throw Error(fmt::format("{} {}; the result was not written.", target.string(), why));
  }
  fs::rename(partial, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(partial, ignored);
    throw Error(fmt::format("Cannot rename {} to {}: {}.", partial.string(), target.string(), ec.message()));
  }
}

std::vector<fs::path> partial_files_of(const fs::path& target) {
  std::vector<fs::path> found;
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string stem = target.filename().string() + ".";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() > stem.size() + 8 && name.compare(0, stem.size(), stem) == 0 &&
        name.compare(name.size() - 8, 8, ".partial") == 0)
      found.push_back(e.path());
  }
  return found;
}

void write_text_file_atomically(const fs::path& file, const std::string& text) {
  // Before the temporary file exists, so none is left in /dev.
  if (const auto why = unreplaceable_reason(file); !why.empty())
    throw Error(fmt::format("{} {}; it was not written.", file.string(), why));
  const fs::path tmp = create_partial_file(file);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (out) {
      out << text;
      out.flush();
    }
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw Error(fmt::format("Writing {} failed (disk full, or not writable).", file.string()));
    }
  }
  commit_partial_file(tmp, file);
}

}  // namespace dembench
