#pragma once
// OpenMP's wait policy, chosen for the machine as it is (docs/design.md,
// "Threads and determinism"). libgomp busy-waits at every barrier for about
// 300,000 spins before it sleeps; when a thread's core is taken by another
// process, each barrier then waits for a time slice and `--threads 2` runs
// 30-40x slower than one thread. Passive waiting costs a little on an idle
// machine and avoids that entirely.
#include <string>

namespace dembench::cli {

// The policy for `threads` OpenMP threads when `free_cores` cores are free
// (machine_load.hpp): "passive" when there are fewer of them than threads,
// "" (the runtime's default) else.
std::string wanted_wait_policy(int threads, int free_cores);

// The largest --threads value on the command line (1 when none).
int requested_threads(int argc, const char* const* argv);

// libgomp reads OMP_WAIT_POLICY once, when it is loaded, before main()
// runs. So when the policy is unset and passive waiting is wanted, dembench
// starts itself again with OMP_WAIT_POLICY=passive (exec, same pid and
// arguments); with the variable set, by the user or by that restart, it
// does nothing.
void choose_wait_policy(int argc, char** argv);

}  // namespace dembench::cli
