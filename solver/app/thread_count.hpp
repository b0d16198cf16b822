#pragma once
// How many OpenMP threads a command uses, chosen once before any work.
namespace cfddem::app {

// Below this many particles a scene runs fastest on one thread: each step forks and joins threads
// for a few hundred particles, and on a busy machine a waiting thread costs more than it gains (the
// small bed of 300 particles: 0.46 s on one thread, 1.9-8 s on two while the machine was loaded).
inline constexpr long kParallelFromParticles = 2000;
inline constexpr int kThreadsPerProcessor = 4;

// `requested` is --threads: 0 chooses (OMP_NUM_THREADS when set; else one thread for fewer than
// kParallelFromParticles particles, every processor otherwise; `particles` < 0: not known before
// the bed is read, taken as large). More than kThreadsPerProcessor threads per processor this
// process may use (omp_get_num_procs: its affinity mask, so taskset and SLURM allocations count) is
// refused with core::InputError: such threads only wait for each other, and thousands exhaust
// memory. A few per processor stay allowed (the tests compare 1, 2 and 3 threads on two cores).
int thread_count(int requested, long particles);

}  // namespace cfddem::app
