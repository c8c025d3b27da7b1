// The optimiser hazards of hz_same_tu.cpp, written as real code is (no
// noinline, no MOCKITNOW_MOCKABLE) and built -O2 with mockitnow_instrument's
// default policy: callers in this file must call each function, never
// inline it, merge two calls, drop an unused one, fold its constant result
// or leave out the landing pad of a callee that "cannot throw".
#include "cut/hazards.h"

namespace hzp {

int Callee(int x) { return x * 3; }
int Caller(int x) { return Callee(x) + 1; }

int PureCallee(int x) { return x * 5; }
int PureCaller(int x) { return PureCallee(x) + PureCallee(x); }
int PureDiscard(int x) {
  PureCallee(x);
  return x;
}

int ConstRet() { return 42; }
int ConstRetCaller() { return ConstRet() + 1; }

int g_guards_destroyed = 0;
namespace {
struct Guard {
  ~Guard() { ++g_guards_destroyed; }
};
}  // namespace
void NothrowCallee(int* p) { ++*p; }
int NothrowCaller(int x) {
  Guard g;
  NothrowCallee(&x);
  return x;
}

int Tail(int x) { return Callee(x); }

}  // namespace hzp
