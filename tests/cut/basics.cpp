// Instrumented functions the core tests mock.
#include "cut/basics.h"

#include <cstdio>

namespace Basics {
int Add(int a, int b) { return a + b; }
int Twice(int x) { return 2 * x; }
std::string Greet(const std::string& who) { return "hello " + who; }
void Log(const char* message) { std::fputs(message, stdout); }
bool ReadSize(const std::string& path, int* width, int* height) {
  if (path.empty()) return false;
  *width = 1;
  *height = 1;
  return true;
}
int Safe(int x) noexcept { return x; }
const std::string& Name() {
  static const std::string name = "real name";
  return name;
}
}  // namespace Basics

bool Inventory::Reserve(int item, const std::string& who) {
  if (item < 0 || item >= 8 || who.empty() || stock_[item] == 0) return false;
  --stock_[item];
  return true;
}
int Inventory::Count(int item) const { return item >= 0 && item < 8 ? stock_[item] : 0; }
int Inventory::Release(int item) { return item >= 0 && item < 8 ? ++stock_[item] : 0; }
