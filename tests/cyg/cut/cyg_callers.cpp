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
}  // namespace CygCallers
