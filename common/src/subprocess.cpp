// fork/exec with an argument vector, a log file and a timeout. The child gets
// its own process group so a timeout kills everything it started (mpirun's
// ranks included).
#include "dembench/subprocess.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "dembench/error.hpp"

extern char** environ;

namespace dembench {

std::filesystem::path find_executable(const std::string& name) {
  if (name.find('/') != std::string::npos)
    return access(name.c_str(), X_OK) == 0 ? std::filesystem::path(name) : std::filesystem::path();
  const char* path = std::getenv("PATH");
  std::stringstream ss(path != nullptr ? path : "/usr/local/bin:/usr/bin:/bin");
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (dir.empty()) continue;
    const auto candidate = std::filesystem::path(dir) / name;
    if (access(candidate.c_str(), X_OK) == 0 && !std::filesystem::is_directory(candidate))
      return candidate;
  }
  return {};
}

namespace {

std::vector<std::string> merged_environment(const std::map<std::string, std::string>& extra) {
  std::map<std::string, std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string kv(*e);
    const auto eq = kv.find('=');
    if (eq != std::string::npos) env[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  for (const auto& [k, v] : extra) env[k] = v;
  std::vector<std::string> out;
  for (const auto& [k, v] : env) out.push_back(k + "=" + v);
  return out;
}

struct Child {
  pid_t pid = -1;
};

// Starts argv with stdout/stderr on `out_fd`; returns the pid.
Child spawn(const std::vector<std::string>& argv, const std::filesystem::path& work_dir, int out_fd,
            const std::map<std::string, std::string>& env_extra) {
  if (argv.empty()) throw EngineError("An empty command line cannot be started.");
  const auto exe = find_executable(argv[0]);
  if (exe.empty())
    throw EngineError(fmt::format("'{}' was not found on PATH and cannot be started.", argv[0]));
  std::vector<std::string> env = merged_environment(env_extra);
  std::vector<char*> cargv;
  for (const auto& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
  cargv.push_back(nullptr);
  std::vector<char*> cenv;
  for (const auto& e : env) cenv.push_back(const_cast<char*>(e.c_str()));
  cenv.push_back(nullptr);
  const std::string exe_s = exe.string();
  const std::string dir_s = work_dir.string();
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw EngineError(fmt::format("fork() failed: {}.", std::strerror(errno)));
  if (pid == 0) {
    // Die with the parent: a campaign killed mid-job must not leave an engine
    // writing into a job folder that the rerun is about to redo.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(125);  // the parent died before prctl
    setpgid(0, 0);
    if (!dir_s.empty() && chdir(dir_s.c_str()) != 0) _exit(126);
    const int devnull = open("/dev/null", O_RDONLY);
    if (devnull >= 0) dup2(devnull, STDIN_FILENO);
    dup2(out_fd, STDOUT_FILENO);
    dup2(out_fd, STDERR_FILENO);
    execve(exe_s.c_str(), cargv.data(), cenv.data());
    _exit(127);
  }
  setpgid(pid, pid);
  return Child{pid};
}

ProcessResult wait_for(pid_t pid, std::chrono::seconds timeout,
                       std::chrono::steady_clock::time_point start) {
  ProcessResult r;
  int status = 0;
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) break;
    const auto elapsed = std::chrono::steady_clock::now() - start;
    if (timeout.count() > 0 && elapsed > timeout) {
      kill(-pid, SIGTERM);
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
      kill(-pid, SIGKILL);
      waitpid(pid, &status, 0);
      r.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (r.timed_out) return r;
  if (WIFEXITED(status)) {
    r.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    r.signalled = true;
    r.signal = WTERMSIG(status);
  }
  return r;
}

}  // namespace

ProcessResult run_process(const ProcessSpec& spec) {
  if (!spec.work_dir.empty()) std::filesystem::create_directories(spec.work_dir);
  if (spec.log.has_parent_path()) std::filesystem::create_directories(spec.log.parent_path());
  const std::string log = spec.log.empty() ? std::string("/dev/null") : spec.log.string();
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0)
    throw EngineError(fmt::format("The log file {} could not be opened: {}.", log, std::strerror(errno)));
  const auto start = std::chrono::steady_clock::now();
  Child child;
  try {
    child = spawn(spec.argv, spec.work_dir, fd, spec.env);
  } catch (...) {
    close(fd);
    throw;
  }
  close(fd);
  return wait_for(child.pid, spec.timeout, start);
}

std::optional<std::string> capture_output(const std::vector<std::string>& argv,
                                          std::chrono::seconds timeout) {
  std::array<int, 2> fds{};
  if (pipe2(fds.data(), O_CLOEXEC) != 0) return std::nullopt;
  const auto start = std::chrono::steady_clock::now();
  Child child;
  try {
    child = spawn(argv, {}, fds[1], {});
  } catch (const EngineError&) {
    close(fds[0]);
    close(fds[1]);
    return std::nullopt;
  }
  close(fds[1]);
  std::string out;
  std::thread reader([&] {
    std::array<char, 4096> buf{};
    ssize_t k = 0;
    while ((k = read(fds[0], buf.data(), buf.size())) > 0) out.append(buf.data(), static_cast<std::size_t>(k));
  });
  const auto r = wait_for(child.pid, timeout, start);
  reader.join();
  close(fds[0]);
  if (r.timed_out || r.exit_code == 127) return std::nullopt;
  return out;
}

std::string tail_lines(const std::filesystem::path& file, int n) {
  std::ifstream in(file);
  if (!in) return fmt::format("(the log {} could not be read)", file.string());
  std::deque<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    lines.push_back(line);
    if (static_cast<int>(lines.size()) > n) lines.pop_front();
  }
  std::string out;
  for (const auto& l : lines) out += l + '\n';
  return out;
}

}  // namespace dembench
