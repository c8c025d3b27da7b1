#include "cut/members.h"

namespace MemberCallers {
int HttpPortPlus(int n) { return Config::Port("http") + n; }
int AddTwice(Counter& c, int n) {
  c.Add(n);
  return c.Add(n);
}
int GetPlusOne(const Counter& c) { return c.Get() + 1; }
double TotalArea(const Shape& a, const Shape& b) { return a.Area() + b.Area(); }
std::string Describe(const Shape& s) {
  return s.Name() + "/" + std::to_string(static_cast<int>(s.Area()));
}
int ParseAll() {
  return Parse::Value(1) + Parse::Value(std::string("abc")) + Parse::Value(0.5);
}
std::string PrintBoth(const Printer& p) { return p.Print(1) + "," + p.Print("x"); }
std::string PrintMutable(Printer& p) { return p.Print(2); }
int LargestInt(int a, int b) { return Largest(a, b); }
double LargestDouble(double a, double b) { return Largest(a, b); }
int BoxRoundTrip(Box<int>& b, int v) {
  b.Set(v);
  return b.Get();
}
std::string BoxString(const Box<std::string>& b) { return b.Get(); }
int SmallestInt(int a, int b) { return Smallest(a, b); }
int SumAB(const Both& both) { return both.GetA() + both.GetB(); }
int HiddenValue(const Hidden& h) { return h.Value(); }
}  // namespace MemberCallers
