// Callers inside the DLL under test, in their own file so that -O2 keeps
// the calls (cut/dll.h).
#include "cut/dll.h"

namespace Dll {
int SumOfSquares(int n) {
  int s = 0;
  for (int i = 0; i < n; ++i) s += Square(i);
  return s;
}
std::string NamePlusBang(int x) { return Name(x) + "!"; }
double Louder(double db) { return Gain(db) * 2.0; }
int MixTwice(const Mixer& m, int a, int b) { return 2 * m.Mix(a, b); }
namespace {
__attribute__((noinline)) int Level2(int x) { return Validate(x) + 1; }
__attribute__((noinline)) int Level1(int x) { return Level2(x); }
}  // namespace
int Checked(int x) { return Level1(x); }
}  // namespace Dll
