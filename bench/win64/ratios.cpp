// The Win64 column of the bench (bench/win64/CMakeLists.txt says why it is
// not Google Benchmark): the per-call benchmarks under their Linux names,
// each timed in repetitions interleaved round-robin (so a slow moment of the
// machine touches all of them), reported as the median ns per call and as
// ratios to BM_Plain and BM_HippoMocksFree from the same run.
//   mockitnow_bench_win64 [--quick]     --quick: 3 repetitions of 20 ms
// Exit status 1 if a mock did not answer (a figure of something else).
// HippoMocks enables free-function mocking on Windows for MSVC only; its
// Windows path (VirtualProtect, a patched jmp) is what mingw needs as well.
#define _HIPPOMOCKS__ENABLE_CFUNC_MOCKING_SUPPORT
#define WINCALL  // x64: one calling convention (MSVC builds define it empty too)
#include <hippomocks.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "MockItNow/MockItNow.h"
#include "bench.h"

namespace {

using Clock = std::chrono::steady_clock;

// Keeps `x` alive without a store the loop would not have (the result of
// each call feeds the next, as in the Google Benchmark versions).
inline void Keep(int& x) { asm volatile("" : "+r"(x)); }

bool g_ok = true;
void Check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "mockitnow_bench_win64: %s\n", what);
    g_ok = false;
  }
}

// One timed run of `n` calls of F in a dependent chain: seconds.
template <int (*F)(int)>
double Chain(long n) {
  int x = 1;
  const auto t0 = Clock::now();
  for (long i = 0; i < n; ++i) {
    x = F(x);
    Keep(x);
  }
  const auto t1 = Clock::now();
  Keep(x);
  return std::chrono::duration<double>(t1 - t0).count();
}

struct Bench {
  const char* name;
  // Sets up (a Mocker, a HippoMocks repository...) and times `n` calls.
  double (*run)(long n);
  long n = 0;  // calls per repetition, calibrated
  std::vector<double> ns;
};

double Plain(long n) { return Chain<&Subject_plain>(n); }
double Idle(long n) { return Chain<&Subject_idle>(n); }
double IdlePatchable(long n) { return Chain<&Subject_patch>(n); }

template <int (*F)(int)>
double Mocked(long n, bool fast) {
  MockItNow::Mocker mocker;
  mocker.SetFastRedirect(fast);
  mocker.Register(F, "Subject").DefaultReturn(42);
  Check(F(1) == 42, "the MockItNow mock did not return 42");
  return Chain<F>(n);
}
double MockedReturn(long n) { return Mocked<&Subject_mocked>(n, false); }
double MockedReturnFast(long n) { return Mocked<&Subject_fast>(n, true); }

// REPLAY of `n` recorded calls of F, in record/replay cycles of at most
// 10 000 (the Linux BM_ReplayStrict's length); only the replay is timed.
// What the Mockers report (printed): a replay that reported a failure
// measured something else.
struct CountFailures : MockItNow::Reporter {
  unsigned count = 0;
  void ReportFailure(const MockItNow::Failure& failure) override {
    ++count;
    std::fprintf(stderr, "%s\n", failure.message.c_str());
  }
};

template <int (*F)(int)>
double Replay(long n, bool fast, bool ordered = true) {
  CountFailures failures;
  MockItNow::Reporter* previous = MockItNow::SetReporter(&failures);
  double seconds = 0;
  for (long done = 0; done < n;) {
    const long calls = std::min(n - done, 10000L);
    MockItNow::Mocker mocker;
    mocker.SetFastRedirect(fast);
    mocker.Register(F, "Subject");
    mocker.SetOrdered(ordered);
    MOCKITNOW_RECORD {
      for (long i = 0; i < calls; ++i) F(static_cast<int>(i));
    }
    const auto t0 = Clock::now();
    MOCKITNOW_REPLAY {
      for (long i = 0; i < calls; ++i) {
        int r = F(static_cast<int>(i));
        Keep(r);
      }
    }
    seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    done += calls;
  }
  MockItNow::SetReporter(previous);
  Check(failures.count == 0, "the replay reported failures");
  return seconds;
}
double ReplayStrict(long n) { return Replay<&Subject_mocked>(n, false); }
// The same through the fast redirect's entry (PATCHABLE, SetFastRedirect).
double ReplayStrictFast(long n) { return Replay<&Subject_fast>(n, true); }
// SetOrdered(false): no step is answered in place, every call takes the
// whole path through the trampoline (Session::Select, Perform), as on Linux.
double ReplayUnordered(long n) { return Replay<&Subject_mocked>(n, false, false); }

double HippoMocksFree(long n) {
  MockRepository mocks;
  mocks.OnCallFunc(Subject_hippo).Return(42);
  Check(Subject_hippo(1) == 42, "HippoMocks did not redirect Subject_hippo");
  return Chain<&Subject_hippo>(n);
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const int reps = quick ? 3 : 10;
  const double target = quick ? 0.02 : 0.2;  // seconds per repetition
  std::vector<Bench> benches = {
      {"BM_Plain", &Plain},
      {"BM_Idle", &Idle},
      {"BM_IdlePatchable", &IdlePatchable},
      {"BM_MockedReturn", &MockedReturn},
      {"BM_MockedReturnFast", &MockedReturnFast},
      {"BM_ReplayStrict", &ReplayStrict},
      {"BM_ReplayStrictFast", &ReplayStrictFast},
      {"BM_ReplayUnordered/10000", &ReplayUnordered},
      {"BM_HippoMocksFree", &HippoMocksFree},
  };
  for (Bench& b : benches) {  // calibrate: about `target` seconds per repetition
    long n = 1000;
    double s = b.run(n);
    while (s < target / 10 && n < (1L << 30)) {
      n *= 4;
      s = b.run(n);
    }
    b.n = std::max(1000L, static_cast<long>(n * (target / std::max(s, 1e-9))));
  }
  for (int r = 0; r < reps; ++r)
    for (Bench& b : benches) b.ns.push_back(1e9 * b.run(b.n) / static_cast<double>(b.n));
  const double plain = Median(benches.front().ns);
  const double hippo = Median(benches.back().ns);
  std::printf("Win64 (mingw-w64, under wine): median of %d repetitions, ratios from this run\n",
              reps);
  std::printf("%-24s %10s %12s %22s\n", "benchmark", "ns/call", "x BM_Plain",
              "x BM_HippoMocksFree");
  for (const Bench& b : benches) {
    const double m = Median(b.ns);
    std::printf("%-24s %10.2f %12.2f %22.2f\n", b.name, m, m / plain, m / hippo);
  }
  return g_ok ? 0 : 1;
}
