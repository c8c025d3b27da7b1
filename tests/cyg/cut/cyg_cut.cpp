// Instrumented functions the instrument-functions suite mocks.
#include "cut/cyg_cut.h"

#include <cstdio>
#include <cstring>

namespace Cyg {
int Add(int a, int b) { return a + b; }
#if defined(__i386__)
__attribute__((regparm(3))) int AddRegparm(int a, int b, int c) { return a + 10 * b + 100 * c; }
__attribute__((fastcall)) int AddFastcall(int a, int b, int c) { return a + 10 * b + 100 * c; }
#endif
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

double Mix(int i, double d, const char* text, long* slot) {
  return i + d + static_cast<double>(std::strlen(text)) + static_cast<double>(*slot);
}
std::size_t Length(const std::string& s) { return s.size(); }
std::size_t CountChar(std::string s, char c) {
  std::size_t n = 0;
  for (char x : s) n += x == c;
  return n;
}
double MixedSum(Mixed m) { return m.x + static_cast<double>(m.n); }
int PairProduct(Pair p) { return p.a * p.b; }
long BigSum(Big b) { return b.a + b.b + b.c; }
long Sum8(long a, long b, long c, long d, long e, long f, long g, long h) {
  return a + b + c + d + e + f + g + h;
}
double Doubles9(double a, double b, double c, double d, double e, double f, double g,
                double h, double y) {
  return a + b + c + d + e + f + g + h + 100 * y;
}
int Ignores(int used, [[maybe_unused]] int unused) { return used * 3; }

int Counter::Get(int i) const { return value_ + i; }
long Counter::Named(const std::string& name, long id) {
  return static_cast<long>(name.size()) + id + value_;
}
int Counter::Bump() { return ++value_; }
}  // namespace Cyg

namespace CygCallers {
int DoubledInline(int x) { return Cyg::Doubled(x) + 1; }
}  // namespace CygCallers

// Inlined twice into FirstBytes, each copy keeping a load of its own, so the
// debug information keeps both (clang records no copy of Doubled: it
// becomes part of the caller's lea).
namespace Cyg {
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wattributes"
__attribute__((always_inline)) int FirstByte(const char* s) { return s[0] * 3; }
#pragma GCC diagnostic pop
}  // namespace Cyg

namespace CygCallers {
int FirstBytes(const char* s) { return Cyg::FirstByte(s) + Cyg::FirstByte(s + 1); }
}  // namespace CygCallers

// Last in the file: the inlining tests name line numbers above.
namespace Cyg {
unsigned char Halve(unsigned char x) { return x / 2; }
}  // namespace Cyg
