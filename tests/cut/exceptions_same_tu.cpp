// A callee and its caller in one TU. Without noinline + weak (what
// MOCKITNOW_MOCKABLE expands to) the optimiser may infer the callee cannot
// throw and drop the caller's unwind entries; with them it must not.
#include "cut/exceptions.h"

namespace ExcSameTu {
__attribute__((noinline, weak)) int Probe(int x) { return x; }
int ProbeCaller(int x) {
  Exc::Guard g;
  return Probe(x) + 1;
}
}  // namespace ExcSameTu
