#include "cut/fast.h"

#include <stdexcept>

namespace Fast {
int Triple(int x) { return 3 * x + 1; }
double Scale(double a, double b) { return a * b; }
int Checked(int x) {
  if (x < 0) throw std::invalid_argument("negative");
  return x;
}
int Sum(int a, int b, int c, int d, int e, int f, int g) { return a + b + c + d + e + f + g; }
}  // namespace Fast
