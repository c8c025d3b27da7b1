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

signed char Small(int x) { return static_cast<signed char>(x - 100); }
unsigned short Port(int x) { return static_cast<unsigned short>(60000 + x); }
bool IsEven(int x) { return x % 2 == 0; }
long long Wide(int x) { return static_cast<long long>(x) << 33; }
Mode ModeOf(int x) { return x > 0 ? Mode::kOn : Mode::kOff; }
const char* Label(int x) { return x > 0 ? "positive" : "other"; }
int& Cell(int x) {
  static int cells[2] = {10, 20};
  return cells[x & 1];
}
}  // namespace Fast
