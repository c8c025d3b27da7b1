// Code under test that calls the mocked functions from another TU.
#include "cut/basics.h"

namespace Callers {
int SumOfAdds(int n) {
  int s = 0;
  for (int i = 0; i < n; ++i) s += Basics::Add(i, i);
  return s;
}
std::string Welcome(const std::string& who) { return Basics::Greet(who) + "!"; }
int ReserveTwo(Inventory& inv) {
  return static_cast<int>(inv.Reserve(1, "a")) + static_cast<int>(inv.Reserve(2, "b"));
}
int Area(const std::string& path) {
  int w = 0, h = 0;
  if (!Basics::ReadSize(path, &w, &h)) return -1;
  return w * h;
}
int CountThenRelease(Inventory& inv, int item) {
  int c = inv.Count(item);
  return c * 100 + inv.Release(item);
}
}  // namespace Callers
