// Thread CPU time for the manual-time benchmarks (BM_Replay*, BM_Spy,
// BM_HippoMocksReplay): the machine is shared, so wall time would include
// other people's work.
#ifndef MOCKITNOW_BENCH_THREAD_TIME_H_
#define MOCKITNOW_BENCH_THREAD_TIME_H_

#include <time.h>

inline double ThreadSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

#endif  // MOCKITNOW_BENCH_THREAD_TIME_H_
