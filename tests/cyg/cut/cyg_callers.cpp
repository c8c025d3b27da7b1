// Callers of the mocked functions, in another translation unit so that every
// call reaches the function's own code even at -O2.
#include <stdexcept>

#include "cut/cyg_cut.h"

namespace CygCallers {
int Add(int a, int b) { return Cyg::Add(a, b); }
int AnswerTwice() { return Cyg::Answer() + Cyg::Answer(); }
long* Where() { return Cyg::Where(); }
float Ratio(int n) { return Cyg::Ratio(n); }
double Scale(double x) { return Cyg::Scale(x); }
long double Precise(long double x) { return Cyg::Precise(x); }
int PairSum(int a) {
  Cyg::Pair p = Cyg::MakePair(a);
  return p.a + p.b;
}
std::string Welcome(const std::string& who) { return Cyg::Greet(who) + "!"; }
int LogTwice(int level) {
  Cyg::Log(level);
  Cyg::Log(level);
  return level;
}
#if defined(__i386__)
int AddRegparm(int a, int b, int c) { return Cyg::AddRegparm(a, b, c); }
int AddFastcall(int a, int b, int c) { return Cyg::AddFastcall(a, b, c); }
#endif
int AddOrMinusOne(int a, int b) {
  try {
    return Cyg::Add(a, b);
  } catch (const std::runtime_error&) {
    return -1;
  }
}
int AnswerThenAdd() {
  int first = Cyg::Answer() * 100;
  return first + Cyg::Add(1, 2);
}
int Get(const Cyg::Counter& c, int i) { return c.Get(i); }
int Bump(Cyg::Counter& c) { return c.Bump(); }
int Recurse(int n) { return Cyg::Recurse(n); }
int DoubledCall(int x) { return Cyg::Doubled(x) + 1; }
int Area() {
  int w = 0, h = 0;
  if (!Cyg::ReadSize(&w, &h)) return -1;
  return w * h;
}
long ManyLive(long x) {
  // Six values that the optimiser keeps in callee-saved registers across the
  // call: a mock that resumed with a wrong register file would change them.
  volatile long seed = x;
  long a = seed * 3, b = seed * 5, c = seed * 7, d = seed * 11, e = seed * 13,
       f = seed * 17;
  int r = Cyg::Add(static_cast<int>(a), static_cast<int>(b));
  return a + 2 * b + 3 * c + 4 * d + 5 * e + 6 * f + r;
}
namespace {
struct Cleanup {
  int* n;
  ~Cleanup() { ++*n; }
};
}  // namespace
int AddWithCleanup(int a, int b, int* destroyed) {
  Cleanup c{destroyed};
  return Cyg::Add(a, b);
}
double Mix(int i, double d, const char* text, long* slot) {
  return Cyg::Mix(i, d, text, slot);
}
std::size_t Length(const std::string& s) { return Cyg::Length(s); }
std::size_t CountChar(const std::string& s, char c) { return Cyg::CountChar(s, c); }
double MixedSum(double x, long n) { return Cyg::MixedSum({x, n}); }
int PairProduct(int a, int b) { return Cyg::PairProduct({a, b}); }
long BigSum(long a, long b, long c) { return Cyg::BigSum({a, b, c}); }
long Sum8(long base) {
  return Cyg::Sum8(base + 1, base + 2, base + 3, base + 4, base + 5, base + 6, base + 7,
                   base + 8);
}
double Doubles9(double base) {
  return Cyg::Doubles9(base + 1, base + 2, base + 3, base + 4, base + 5, base + 6,
                       base + 7, base + 8, 0.5);
}
int Ignores(int used, int unused) { return Cyg::Ignores(used, unused); }
long Named(Cyg::Counter& c, const std::string& name, long id) { return c.Named(name, id); }
int NoDebug(int a, int b) { return CygNoDebug(a, b); }
int Unoptimised(int a, int b) { return CygUnoptimised(a, b); }
}  // namespace CygCallers
