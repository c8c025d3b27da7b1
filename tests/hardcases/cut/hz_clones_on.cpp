// Instrumented, with gcc's cloning put back after mockitnow_instrument's
// -fno-ipa-cp-clone -fno-partial-inlining (-O2 -fipa-cp-clone
// -fpartial-inlining): the callers here call clones of the functions, which
// MockItNow must report rather than let the mock be bypassed in silence.
#include "cut/hazards.h"

namespace hz {

// Partial inlining: the early return is inlined into the callers, the rest
// becomes `SplitOn(int) [clone .part.0]`.
int SplitOn(int x) {
  if (x < 0) return 0;
  int s = 0;
  for (int i = 0; i < x; ++i) s += Heavy(i) * i;
  return s + Heavy(s) + Heavy(s + 1) + Heavy(s + 2);
}
int SplitOnCaller(int x) { return SplitOn(x) + SplitOn(x + 1); }

// IPA-CP: every caller passes k = 7, so gcc makes `Spec(int, int)
// [clone .constprop.0]` with k folded in and calls that.
int g_spec_bias = 1;
__attribute__((noinline)) int Spec(int x, int k) {
  int r = 0;
  for (int i = 0; i < k; ++i) r += x * i + g_spec_bias * k;
  return r;
}
int SpecCallerA(int x) { return Spec(x, 7); }
int SpecCallerB(int x) { return Spec(x + 1, 7) + 1; }

// IPA-SRA would pass only the fields used (`.isra`), but not for a function
// callers outside the TU may call: this one keeps its signature.
__attribute__((noinline)) int Sra(const SraBig& b, int /*unused*/) { return b.a * 3 + b.c; }
int SraCaller(int x) {
  SraBig b{x, 2, x + 1, 4, 5, 6};
  return Sra(b, 9);
}

}  // namespace hz
