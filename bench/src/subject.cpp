// The function the micro-benchmarks call, in a translation unit of its own
// (no caller can see through it). Compiled once per variant, see
// CMakeLists.txt; BENCH_VARIANT names the copy.
#include "bench.h"

#define BENCH_CAT2(a, b) a##_##b
#define BENCH_CAT(a, b) BENCH_CAT2(a, b)

__attribute__((noinline)) int BENCH_CAT(Subject, BENCH_VARIANT)(int x) {
  return x * 3 + 1;
}

__attribute__((noinline)) int BENCH_CAT(Spied, BENCH_VARIANT)(int a, int b) {
  return a + b;
}
