// HippoMocks 5 (Debian's `hippomocks` package), measured beside MockItNow.
// Its own translation unit: HippoMocks' macros (OnCall, ExpectCall, ...) and
// Google Mock's must not meet.
//
//   BM_HippoMocksFree       OnCallFunc(f).Return(42) on a free function:
//                           HippoMocks overwrites f's first bytes with a
//                           `jmp` to its replacement (a 5-byte rel32 jump
//                           when in reach, else 14 bytes).
//   BM_HippoMocksInterface  OnCall(mock, Service::Compute).Return(42) on a
//                           mock built from an interface (a fake vtable).
//   BM_HippoMocksReplay/N   ExpectCallFunc(f).With(i).Return(i) for N
//                           calls, then the N calls in that order, per call
//                           (CPU time of the calls alone, as
//                           BM_ReplayStrict): HippoMocks' form of what a
//                           MockItNow RECORD/REPLAY block does.
//
// The free function lives in peer_subject.cpp, uninstrumented, aligned to
// 16 bytes so that even the 14-byte patch stays inside its own slot. Both
// benchmarks check the mocked value on the first call and at the end: a
// HippoMocks that did not patch (or an -O2 caller that saw through the
// call) is an error, not a fast figure.
#include <benchmark/benchmark.h>

#include <HippoMocks/hippomocks.h>

#include "bench.h"
#include "thread_time.h"

// Outside the anonymous namespace on purpose: an interface with internal
// linkage and no derived class in this translation unit lets gcc -O2
// devirtualise service->Compute() into the pure virtual (HippoMocks builds
// its mock behind the compiler's back), and the benchmark aborts.
struct HippoService {
  virtual ~HippoService() = default;
  virtual int Compute(int x) = 0;
};

namespace {

void BM_HippoMocksFree(benchmark::State& state) {
  MockRepository mocks;
  mocks.OnCallFunc(Subject_hippo).Return(42);
  int x = Subject_hippo(1);  // warm up, and the patch is really there
  if (x != 42) {
    state.SkipWithError("HippoMocks did not redirect Subject_hippo");
    return;
  }
  for (auto _ : state) {
    x = Subject_hippo(x);
    benchmark::DoNotOptimize(x);
  }
  if (x != 42) state.SkipWithError("the HippoMocks mock did not return 42");
}
BENCHMARK(BM_HippoMocksFree);

void BM_HippoMocksInterface(benchmark::State& state) {
  MockRepository mocks;
  HippoService* service = mocks.Mock<HippoService>();
  mocks.OnCall(service, HippoService::Compute).Return(42);
  benchmark::DoNotOptimize(service);
  int x = service->Compute(1);
  if (x != 42) {
    state.SkipWithError("the HippoMocks interface mock did not return 42");
    return;
  }
  for (auto _ : state) {
    x = service->Compute(x);
    benchmark::DoNotOptimize(x);
  }
  if (x != 42) state.SkipWithError("the HippoMocks interface mock did not return 42");
}
BENCHMARK(BM_HippoMocksInterface);

void BM_HippoMocksReplay(benchmark::State& state) {
  const int calls = static_cast<int>(state.range(0));
  for (auto _ : state) {
    MockRepository mocks;
    for (int i = 0; i < calls; ++i) mocks.ExpectCallFunc(Subject_hippo).With(i).Return(i + 1);
    long long sum = 0;
    const double t0 = ThreadSeconds();
    for (int i = 0; i < calls; ++i) {
      int r = Subject_hippo(i);
      benchmark::DoNotOptimize(r);
      sum += r;
    }
    const double t1 = ThreadSeconds();
    state.SetIterationTime((t1 - t0) / calls);
    // Every call answered by its own expectation: sum of 1..calls.
    if (sum != static_cast<long long>(calls) * (calls + 1) / 2) {
      state.SkipWithError("HippoMocks did not answer every call from its expectation");
      return;
    }
  }
}
BENCHMARK(BM_HippoMocksReplay)->UseManualTime()->Iterations(3)->Arg(1000)->Arg(10000);

}  // namespace
