#include "cut/params.h"

namespace ParCallers {
long Widths() {
  return Par::Widths(-1, 255, -300, 60000, -70000, 4000000000u, -5000000000000LL, true);
}
int DerefOf(int v) { return Par::Deref(&v); }
int BumpTwice(int start) {
  int x = start;
  Par::Bump(x);
  Par::Bump(x);
  return x;
}
std::size_t LengthOf(const char* s) { return Par::Length(std::string(s)); }
std::string SinkOf(const char* s) { return Par::Sink(std::string(s)); }
int OwnOf(int v) { return Par::Own(std::make_unique<int>(v)); }
int ManhattanOf(int x, int y) { return Par::Manhattan(Point{x, y}); }
double WidthOf(double lo, double hi) { return Par::Width(Span{lo, hi}); }
long BlockSumOf(long base) {
  return Par::BlockSum(Block{{base, base + 1, base + 2, base + 3, base + 4, base + 5}});
}
int TrackedOf(int id) { return Par::TrackedId(Tracked(id)); }
int DivideOr(int a, int b, int fallback) {
  int q = -1, r = -1;
  if (!Par::Divide(a, b, &q, &r)) return fallback;
  return q * 1000 + r;
}
std::string SplitJoin(const std::string& s) {
  std::string head = "?", tail = "?";
  Par::Split(s, head, tail);
  return tail + "|" + head;
}
double ManyOf(int base) {
  return Par::Many(base + 1, base + 2, base + 3, base + 4, base + 5, base + 6, base + 7,
                   base + 8, base + 0.5, base + 1.5, base + 2.5, base + 3.5, base + 4.5,
                   base + 5.5, base + 6.5, base + 7.5, base + 8.5, base + 9.5);
}
long double MixedOf() {
  return Par::Mixed(1.5f, 2.25L, Block{{1, 2, 3, 4, 5, 6}}, 7, Span{8, 10});
}
}  // namespace ParCallers
