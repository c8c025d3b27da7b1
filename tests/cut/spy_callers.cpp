#include "cut/spy.h"

namespace SpyCallers {
int Checkout(int items) {
  int ok = 0;
  for (int i = 0; i < items; ++i) ok += Audit::Write("checkout", i) ? 1 : 0;
  return ok;
}
int FillTwice(int seed) {
  int a = 0, b = 0;
  Audit::Fill(seed, &a);
  Audit::Fill(seed + 1, &b);
  return a + b;
}
int TakeOf(int v) { return Audit::Take(std::make_unique<int>(v)); }
double ScaleSum() {
  double a = Audit::Scale(1.5, 2.0f);
  return a + Audit::Scale(-0.25, 4.0f);
}
int AppendAll(Journal& a, Journal& b) {
  a.Append("x");
  b.Append("y");
  return a.Append("z");
}
}  // namespace SpyCallers
