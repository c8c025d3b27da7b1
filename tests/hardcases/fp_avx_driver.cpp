// Built with -mavx (or -mavx512f for HC_AVX512): runs the suite for the wide
// vector types. Called only after a run-time CPU check; this TU has no static
// initialisers, so nothing in it runs on a CPU without the extension.
#include "cut/fp_avx.h"
#include "cut/fp.h"
#include "fp_suite.h"

namespace hc {
#if defined(HC_AVX512)
SuiteResult RunM512d(std::size_t n) {
  return RunFpSuite<__m512d, double>(&hc_pick_m512d, "hc_pick_m512d", hc_seen_a,
                                     hc_seen_b, LaneSpecials<__m512d>(SpecialsF64()),
                                     n, 0x512d);
}
#else
SuiteResult RunM256d(std::size_t n) {
  return RunFpSuite<__m256d, double>(&hc_pick_m256d, "hc_pick_m256d", hc_seen_a,
                                     hc_seen_b, LaneSpecials<__m256d>(SpecialsF64()),
                                     n, 0x256d);
}
#endif
}  // namespace hc
