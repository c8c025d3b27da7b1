// Instrumented functions the instrument-functions suite mocks.
#include "cut/cyg_cut.h"

#include <cstdio>

namespace Cyg {
int Add(int a, int b) { return a + b; }
int Answer() { return 42; }
long* Where() {
  static long here = 5;
  return &here;
}
float Ratio(int n) { return static_cast<float>(n) / 2.0f; }
double Scale(double x) { return x * 3.0; }
long double Precise(long double x) { return x / 3.0L; }
Pair MakePair(int a) { return {a, a + 1}; }
std::string Greet(const std::string& who) { return "hello " + who; }
void Log(int level) { std::printf("log %d\n", level); }
int Safe(int x) noexcept { return x; }
// Recursion through a volatile pointer: gcc -O2 turns direct self-recursion
// into a loop even when the function is noinline + weak (seen with -pg
// -mfentry), and a loop makes one call, not n + 1.
int (*volatile recurse_again)(int) = &Recurse;
int Recurse(int n) { return n == 0 ? 0 : n + recurse_again(n - 1); }

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wattributes"
__attribute__((always_inline)) int Doubled(int x) { return 2 * x; }
#pragma GCC diagnostic pop

bool ReadSize(int* width, int* height) {
  *width = 1;
  *height = 1;
  return true;
}

int Counter::Get(int i) const { return value_ + i; }
int Counter::Bump() { return ++value_; }
}  // namespace Cyg

namespace CygCallers {
int DoubledInline(int x) { return Cyg::Doubled(x) + 1; }
}  // namespace CygCallers
