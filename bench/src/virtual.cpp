// A plain virtual call target, uninstrumented (BM_Virtual).
#include "bench.h"

namespace {
struct Square : Shape {
  int Area(int x) override { return x * 3 + 1; }
};
}  // namespace

Shape* MakeShape() { return new Square; }
