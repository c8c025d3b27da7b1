// Instrumented, -O2 on every leg: callees with same-TU callers.
#include "cut/hazards.h"

#define MOCKITNOW_NO_GTEST
#include <MockItNow/MockItNow.h>  // MOCKITNOW_MOCKABLE

namespace hz {

int InlCallee(int x) { return x * 3; }
int InlCaller(int x) { return InlCallee(x) + 1; }
MOCKITNOW_MOCKABLE int InlCalleeM(int x) { return x * 3; }
int InlCallerM(int x) { return InlCalleeM(x) + 1; }

__attribute__((noinline)) int PureCallee(int x) { return x * 5; }
int PureCaller(int x) { return PureCallee(x) + PureCallee(x); }
int PureDiscard(int x) {
  PureCallee(x);
  return x;
}
MOCKITNOW_MOCKABLE int PureCalleeM(int x) { return x * 5; }
int PureCallerM(int x) { return PureCalleeM(x) + PureCalleeM(x); }
int PureDiscardM(int x) {
  PureCalleeM(x);
  return x;
}

__attribute__((noinline)) int ConstRet() { return 42; }
int ConstRetCaller() { return ConstRet() + 1; }
MOCKITNOW_MOCKABLE int ConstRetM() { return 42; }
int ConstRetCallerM() { return ConstRetM() + 1; }

int g_guards_destroyed = 0;
namespace {
struct Guard {
  ~Guard() { ++g_guards_destroyed; }
};
}  // namespace
__attribute__((noinline)) void NothrowCallee(int* p) { ++*p; }
int NothrowCaller(int x) {
  Guard g;
  NothrowCallee(&x);
  return x;
}
MOCKITNOW_MOCKABLE void NothrowCalleeM(int* p) { ++*p; }
int NothrowCallerM(int x) {
  Guard g;
  NothrowCalleeM(&x);
  return x;
}

int Split(int x) {
  if (x < 0) return 0;
  int s = 0;
  for (int i = 0; i < x; ++i) s += Heavy(i) * i;
  return s + Heavy(s) + Heavy(s + 1) + Heavy(s + 2);
}
int SplitCaller(int x) { return Split(x) + Split(x + 1); }
MOCKITNOW_MOCKABLE int SplitM(int x) {
  if (x < 0) return 0;
  int s = 0;
  for (int i = 0; i < x; ++i) s += Heavy(i) * i;
  return s + Heavy(s) + Heavy(s + 1) + Heavy(s + 2);
}
int SplitCallerM(int x) { return SplitM(x) + SplitM(x + 1); }

int FactPlain(int n) { return n <= 1 ? 1 : n * FactPlain(n - 1); }
MOCKITNOW_MOCKABLE int FactM(int n) { return n <= 1 ? 1 : n * FactM(n - 1); }

int DeclaredPure(int x) { return x * 13; }  // its callers are elsewhere

int HeaderInlineUser(int x) { return HeaderInline(x) + 1; }

}  // namespace hz
