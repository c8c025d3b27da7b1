#include "cut/params.h"

#include <cstdlib>
#include <utility>

int Tracked::alive = 0;

namespace Par {
long Widths(std::int8_t a, std::uint8_t b, std::int16_t c, std::uint16_t d, std::int32_t e,
            std::uint32_t f, std::int64_t g, bool h) {
  return a + b + c + d + e + static_cast<long>(f) + g + (h ? 1000 : 0);
}
int Deref(const int* p) { return *p; }
void Bump(int& x) { ++x; }
std::size_t Length(const std::string& s) { return s.size(); }
std::string Sink(std::string&& s) { return std::move(s); }
int Own(std::unique_ptr<int> p) { return p ? *p : -1; }
int Manhattan(Point p) { return std::abs(p.x) + std::abs(p.y); }
double Width(Span s) { return s.hi - s.lo; }
long BlockSum(Block b) {
  long s = 0;
  for (long v : b.v) s += v;
  return s;
}
int TrackedId(Tracked t) { return t.id; }
bool Divide(int a, int b, int* quotient, int* remainder) {
  if (b == 0) return false;
  *quotient = a / b;
  *remainder = a % b;
  return true;
}
void Split(const std::string& s, std::string& head, std::string& tail) {
  std::size_t at = s.find(' ');
  head = s.substr(0, at);
  tail = at == std::string::npos ? "" : s.substr(at + 1);
}
double Many(int i1, int i2, int i3, int i4, int i5, int i6, int i7, int i8, double d1,
            double d2, double d3, double d4, double d5, double d6, double d7, double d8,
            double d9, double d10) {
  // Weighted so a swapped or lost argument changes the result.
  return i1 * 1 + i2 * 2 + i3 * 3 + i4 * 4 + i5 * 5 + i6 * 6 + i7 * 7 + i8 * 8 + d1 * 11 +
         d2 * 12 + d3 * 13 + d4 * 14 + d5 * 15 + d6 * 16 + d7 * 17 + d8 * 18 + d9 * 19 +
         d10 * 20;
}
long double Mixed(float f, long double ld, Block b, int i, Span s) {
  return f + ld * 10 + BlockSum(b) * 100 + i * 1000 + Width(s) * 10000;
}
}  // namespace Par
