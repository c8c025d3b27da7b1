// Callers of the i386 convention functions, in their own translation unit.
#include "cut/i386_conventions.h"

namespace ConvCallers {
int Reg1(int a, int b, int c) { return Conv::Reg1(a, b, c); }
int Reg2(int a, int b, int c) { return Conv::Reg2(a, b, c); }
int Reg3(int a, int b, int c) { return Conv::Reg3(a, b, c); }
int Fast(int a, int b, int c) { return Conv::Fast(a, b, c); }
int Std(int a, int b, int c) { return Conv::Std(a, b, c); }
int ThisFree(int a, int b, int c) { return Conv::ThisFree(a, b, c); }
long long Wide(long long a, int b) { return Conv::Wide(a, b); }
float Flt(float x, int k) { return Conv::Flt(x, k); }
double Dbl(double x, int k) { return Conv::Dbl(x, k); }
long double LDbl(long double x, int k) { return Conv::LDbl(x, k); }
Big MakeBig(int a, int b, int c) { return Conv::MakeBig(a, b, c); }
Big RegBig(int a, int b) { return Conv::RegBig(a, b); }
double StdDbl(double x, int k) { return Conv::StdDbl(x, k); }
long long FastWide(int a, long long b) { return Conv::FastWide(a, b); }
Big Reading(const Meter& m, int scale) { return m.Reading(scale); }
int Add(Meter& m, int x, int y) { return m.Add(x, y); }
int FastAdd(Meter& m, int x, int y) { return m.FastAdd(x, y); }
int StdAdd(Meter& m, int x, int y) { return m.StdAdd(x, y); }
int RegAdd(Meter& m, int x, int y) { return m.RegAdd(x, y); }
long double Scaled(const Meter& m, long double x) { return m.Scaled(x); }
Big ThisBig(const Meter& m, int x) { return m.ThisBig(x); }
double SumDbl(int n) {
  double s = 0;
  for (int i = 0; i < n; ++i) s += Conv::Dbl(1.0, i);
  return s;
}
}  // namespace ConvCallers
