// MockItNow's benchmarks (Google Benchmark). Names are fixed: bench/report.py
// and docs/performance.md refer to them. Every subject is an out-of-line
// function in another translation unit, and every result goes through
// benchmark::DoNotOptimize, so nothing folds away.
#include <benchmark/benchmark.h>
#include <gmock/gmock.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>

#include <vector>

#include "MockItNow/MockItNow.h"
#include "bench.h"
#include "thread_time.h"

// Counts every operator new, so the benchmarks can show that a mocked call
// allocates nothing in steady state (counter "allocs_per_call").
static std::atomic<unsigned long long> g_allocations{0};
void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

constexpr int kReplayCalls = 10000;  // calls per record/replay cycle
constexpr int kCycleIterations = 20; // cycles timed per repetition

// ---- the cost of one call, plain vs. instrumented ---------------------------

void BM_Plain(benchmark::State& state) {
  int x = 1;
  for (auto _ : state) {
    x = Subject_plain(x);
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_Plain);

void BM_Idle(benchmark::State& state) {  // -pg -mfentry, no Mocker alive
  int x = 1;
  for (auto _ : state) {
    x = Subject_idle(x);
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_Idle);

void BM_IdlePatchable(benchmark::State& state) {  // NOP pad, nothing registered
  int x = 1;
  for (auto _ : state) {
    x = Subject_patch(x);
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_IdlePatchable);

void ActiveUnmocked(benchmark::State& state, int registered) {
  MockItNow::Mocker mocker;
  for (int i = 0; i < registered; ++i) mocker.Register(kMany[i], "Many");
  int x = 1;
  for (auto _ : state) {
    x = Subject_idle(x);  // instrumented, not registered
    benchmark::DoNotOptimize(x);
  }
}
void BM_ActiveUnmocked(benchmark::State& state) { ActiveUnmocked(state, kManyCount); }
BENCHMARK(BM_ActiveUnmocked);
// Extra: the same with one registration (lookup cost independent of count).
void BM_ActiveUnmocked_1reg(benchmark::State& state) { ActiveUnmocked(state, 1); }
BENCHMARK(BM_ActiveUnmocked_1reg);

// ---- mocked calls -------------------------------------------------------------

// REGISTER(F).DefaultReturn(42), then F in a dependent chain. A template,
// so the loop calls F directly, as code under test would.
template <int (*F)(int)>
void MockedReturn(benchmark::State& state, const char* name, bool fast) {
  MockItNow::Mocker mocker;
  mocker.SetFastRedirect(fast);
  mocker.Register(F, name).DefaultReturn(42);
  int x = 1;
  x = F(x);  // warm up
  const unsigned long long a0 = g_allocations.load();
  for (auto _ : state) {
    x = F(x);
    benchmark::DoNotOptimize(x);
  }
  state.counters["allocs_per_call"] =
      static_cast<double>(g_allocations.load() - a0) / static_cast<double>(state.iterations());
  if (x != 42) state.SkipWithError("the mock did not return 42");
}
void BM_MockedReturn(benchmark::State& state) {
  MockedReturn<&Subject_mocked>(state, "Subject_mocked", false);
}
BENCHMARK(BM_MockedReturn);
// The same over a PATCHABLE pad registered with SetFastRedirect(true): the
// pad jumps to a fast stub, and the mock returns straight to this loop.
void BM_MockedReturnFast(benchmark::State& state) {
  MockedReturn<&Subject_fast>(state, "Subject_fast", true);
}
BENCHMARK(BM_MockedReturnFast);

// Extra: the mocked call at the bottom of a chain of four (uninstrumented,
// out-of-line) callers, each of which returns after it. A redirect that left
// the hook's call unpaired would have every one of those returns predicted
// one entry off; BM_MockedReturnDeep - BM_MockedReturn is what the chain
// adds to the call, BM_PlainDeep the chain over the real, uninstrumented
// subject.
template <int (*F)(int)>
__attribute__((noinline)) int Caller(int x) {
  int r = F(x);
  benchmark::DoNotOptimize(r);  // no tail call: this caller returns itself
  return r;
}
template <int (*F)(int)>
constexpr int (*kFourCallers)(int) = &Caller<&Caller<&Caller<&Caller<F>>>>;

void BM_MockedReturnDeep(benchmark::State& state) {
  MockItNow::Mocker mocker;
  mocker.Register(&Subject_mocked, "Subject_mocked").DefaultReturn(42);
  int x = kFourCallers<&Subject_mocked>(1);
  for (auto _ : state) {
    x = kFourCallers<&Subject_mocked>(x);
    benchmark::DoNotOptimize(x);
  }
  if (x != 42) state.SkipWithError("the mock did not return 42");
}
BENCHMARK(BM_MockedReturnDeep);
void BM_PlainDeep(benchmark::State& state) {
  int x = 1;
  for (auto _ : state) {
    x = kFourCallers<&Subject_plain>(x);
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_PlainDeep);

// Counts what the Mockers report (and prints it): a benchmark whose replay
// failed measured something else.
struct CountFailures : MockItNow::Reporter {
  unsigned count = 0;
  void ReportFailure(const MockItNow::Failure& failure) override {
    ++count;
    std::fprintf(stderr, "%s\n", failure.message.c_str());
  }
};

// REPLAY of kReplayCalls recorded calls; manual time = replay only, per call.
// F and `fast`: as in MockedReturn.
template <int (*F)(int) = &Subject_mocked>
void Replay(benchmark::State& state, bool ignore_args, int calls = kReplayCalls,
            bool ordered = true, bool fast = false) {
  unsigned long long allocs = 0;
  CountFailures failures;
  MockItNow::Reporter* previous = MockItNow::SetReporter(&failures);
  for (auto _ : state) {
    MockItNow::Mocker mocker;
    mocker.SetFastRedirect(fast);
    mocker.Register(F, "Replayed");
    mocker.SetOrdered(ordered);
    MOCKITNOW_RECORD {
      for (int i = 0; i < calls; ++i) {
        F(i);
        if (ignore_args) MOCKITNOW_LAST_CALL().IgnoreArgs();
      }
    }
    const unsigned long long a0 = g_allocations.load();
    const double t0 = ThreadSeconds();
    MOCKITNOW_REPLAY {  // its end verifies the whole recording
      for (int i = 0; i < calls; ++i) {
        int r = F(ignore_args ? -i : i);
        benchmark::DoNotOptimize(r);
      }
    }
    const double t1 = ThreadSeconds();
    allocs += g_allocations.load() - a0;
    state.SetIterationTime((t1 - t0) / calls);
    if (failures.count) state.SkipWithError("replay reported failures");
  }
  MockItNow::SetReporter(previous);
  state.counters["allocs_per_call"] =
      static_cast<double>(allocs) / (static_cast<double>(state.iterations()) * calls);
}
void BM_ReplayStrict(benchmark::State& state) { Replay(state, false); }
void BM_ReplayIgnoreArgs(benchmark::State& state) { Replay(state, true); }
BENCHMARK(BM_ReplayStrict)->UseManualTime()->Iterations(kCycleIterations);
// Extra: the same replay over a PATCHABLE pad registered with
// SetFastRedirect(true), whose return is paired: BM_ReplayStrict less this
// is what the unpaired return of the default mode costs a replayed call,
// and this less BM_MockedReturnFast is the replay's own C++ path.
void BM_ReplayStrictFast(benchmark::State& state) {
  Replay<&Subject_fast>(state, false, kReplayCalls, true, true);
}
BENCHMARK(BM_ReplayStrictFast)->UseManualTime()->Iterations(kCycleIterations);
BENCHMARK(BM_ReplayIgnoreArgs)->UseManualTime()->Iterations(kCycleIterations);
// Extra: per-call replay cost against the recording's length (linear replay
// = a flat line), ordered (the default) and SetOrdered(false).
void BM_ReplayScaling(benchmark::State& state) {
  Replay(state, false, static_cast<int>(state.range(0)));
}
void BM_ReplayUnordered(benchmark::State& state) {
  Replay(state, false, static_cast<int>(state.range(0)), false);
}
BENCHMARK(BM_ReplayScaling)->UseManualTime()->Iterations(5)->Arg(1000)->Arg(10000)->Arg(100000);
BENCHMARK(BM_ReplayUnordered)->UseManualTime()->Iterations(5)->Arg(1000)->Arg(10000);

// Call-through with argument capture, per call (a fresh spy every cycle).
void BM_Spy(benchmark::State& state) {
  for (auto _ : state) {
    MockItNow::Mocker mocker;
    auto spy = mocker.MakeSpy(&Spied_mocked, "Spied_mocked");
    int x = 1;
    const double t0 = ThreadSeconds();
    for (int i = 0; i < kReplayCalls; ++i) {
      x = Spied_mocked(i, x);
      benchmark::DoNotOptimize(x);
    }
    const double t1 = ThreadSeconds();
    state.SetIterationTime((t1 - t0) / kReplayCalls);
    if (spy.CallCount() != static_cast<std::size_t>(kReplayCalls))
      state.SkipWithError("the spy missed calls");
  }
}
BENCHMARK(BM_Spy)->UseManualTime()->Iterations(kCycleIterations);

// ---- the references -------------------------------------------------------------

struct Service {
  virtual ~Service() = default;
  virtual int Compute(int x) = 0;
};
struct MockService : Service {
  MOCK_METHOD(int, Compute, (int), (override));
};

void BM_GMock(benchmark::State& state) {  // the Google Mock equivalent of MockedReturn
  MockService mock;
  EXPECT_CALL(mock, Compute(testing::_)).WillRepeatedly(testing::Return(42));
  Service* service = &mock;
  benchmark::DoNotOptimize(service);
  int x = 1;
  for (auto _ : state) {
    x = service->Compute(x);
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_GMock);

// Extra: Google Mock's cheapest equivalent, a NiceMock with only a default
// action (ON_CALL): no expectation to match, the fast path of gmock.
void BM_GMockNiceOnCall(benchmark::State& state) {
  testing::NiceMock<MockService> mock;
  ON_CALL(mock, Compute(testing::_)).WillByDefault(testing::Return(42));
  Service* service = &mock;
  benchmark::DoNotOptimize(service);
  int x = 1;
  for (auto _ : state) {
    x = service->Compute(x);
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_GMockNiceOnCall);

void BM_Virtual(benchmark::State& state) {
  Shape* shape = MakeShape();
  benchmark::DoNotOptimize(shape);
  int x = 1;
  for (auto _ : state) {
    x = shape->Area(x);
    benchmark::DoNotOptimize(x);
  }
  delete shape;
}
BENCHMARK(BM_Virtual);

// ---- an abstraction-heavy workload, six builds of the same source ----------------

void BM_Workload(benchmark::State& state, double (*run)(const double*, std::size_t)) {
  std::vector<double> data(1000);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<double>(i % 17);
  benchmark::DoNotOptimize(data.data());
  for (auto _ : state) {
    double r = run(data.data(), data.size());
    benchmark::DoNotOptimize(r);
    benchmark::ClobberMemory();
  }
}
BENCHMARK_CAPTURE(BM_Workload, plain, &Workload_plain);
BENCHMARK_CAPTURE(BM_Workload, idle, &Workload_idle);
BENCHMARK_CAPTURE(BM_Workload, patchable, &Workload_patch);
BENCHMARK_CAPTURE(BM_Workload, cyg, &Workload_cyg);
// The same hooks with mockitnow_instrument()'s default inlining policy
// (functions not declared inline stay out of line): its price on this code.
BENCHMARK_CAPTURE(BM_Workload, idle_default_policy, &Workload_idle_policy);
BENCHMARK_CAPTURE(BM_Workload, patchable_default_policy, &Workload_patch_policy);

}  // namespace

BENCHMARK_MAIN();
