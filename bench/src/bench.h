// Declarations shared by the benchmark sources. Every variant of the
// subject and the workload has its own name, so the seven copies link into
// one executable.
#ifndef MOCKITNOW_BENCH_H_
#define MOCKITNOW_BENCH_H_

#include <cstddef>

#define BENCH_DECLARE_VARIANT(v)                          \
  int Subject_##v(int x);                                 \
  int Spied_##v(int a, int b);                            \
  double Workload_##v(const double* data, std::size_t n);

BENCH_DECLARE_VARIANT(plain)
BENCH_DECLARE_VARIANT(idle)
BENCH_DECLARE_VARIANT(patch)
BENCH_DECLARE_VARIANT(mocked)
BENCH_DECLARE_VARIANT(cyg)
BENCH_DECLARE_VARIANT(idle_policy)
BENCH_DECLARE_VARIANT(patch_policy)
BENCH_DECLARE_VARIANT(fast)

// The free function HippoMocks patches (peer_subject.cpp, uninstrumented).
int Subject_hippo(int x);

// 1000 distinct instrumented functions (many.cpp).
constexpr int kManyCount = 1000;
using ManyFn = int (*)(int);
extern ManyFn const kMany[kManyCount];

// Plain virtual call (virtual.cpp, uninstrumented).
struct Shape {
  virtual ~Shape() = default;
  virtual int Area(int x) = 0;
};
Shape* MakeShape();

#endif  // MOCKITNOW_BENCH_H_
