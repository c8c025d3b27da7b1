// A callee and its caller in one TU. Without MOCKITNOW_MOCKABLE (noinline +
// weak; noinline + noipa with gcc on Windows) the optimiser may infer the
// callee cannot throw and drop the caller's unwind entries; with it, it must
// not.
#include <MockItNow/MockItNow.h>  // MOCKITNOW_MOCKABLE

#include "cut/exceptions.h"

namespace ExcSameTu {
MOCKITNOW_MOCKABLE int Probe(int x) { return x; }
int ProbeCaller(int x) {
  Exc::Guard g;
  return Probe(x) + 1;
}
}  // namespace ExcSameTu
