#pragma once
// How many cores are free right now, for choices that depend on it: the
// OpenMP wait policy (docs/design.md §13) and tests that need two cores
// to themselves (an MPI run whose ranks wait a time slice per message when
// another process holds their core).
namespace dembench {

// Logical CPUs minus the tasks that other processes have runnable now
// (/proc/loadavg's count, the calling process excluded), the median of five
// samples 10 ms apart, never below 0. Without /proc: all logical CPUs.
int free_cores();

}  // namespace dembench
