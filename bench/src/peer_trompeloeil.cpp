// trompeloeil (Debian's `libtrompeloeil-cpp-dev`), measured beside MockItNow.
// Its own translation unit, away from Google Mock's macros.
//
//   BM_Trompeloeil  ALLOW_CALL(mock, Compute(_)).RETURN(42), called through
//                   the interface.
#include <benchmark/benchmark.h>

#include <trompeloeil.hpp>

struct TrompeloeilServiceBase {
  virtual ~TrompeloeilServiceBase() = default;
  virtual int Compute(int x) = 0;
};
struct TrompeloeilService : TrompeloeilServiceBase {
  MAKE_MOCK1(Compute, int(int), override);
};

namespace {

void BM_Trompeloeil(benchmark::State& state) {
  TrompeloeilService mock;
  ALLOW_CALL(mock, Compute(trompeloeil::_)).RETURN(42);
  TrompeloeilServiceBase* service = &mock;
  benchmark::DoNotOptimize(service);
  int x = service->Compute(1);
  if (x != 42) {
    state.SkipWithError("the trompeloeil mock did not return 42");
    return;
  }
  for (auto _ : state) {
    x = service->Compute(x);
    benchmark::DoNotOptimize(x);
  }
  if (x != 42) state.SkipWithError("the trompeloeil mock did not return 42");
}
BENCHMARK(BM_Trompeloeil);

}  // namespace
