#include "cut/exceptions.h"

#include <stdexcept>

namespace Exc {
int g_unwound = 0;
int Leaf(int x) {
  if (x < 0) throw std::invalid_argument("negative " + std::to_string(x));
  return x;
}
void VoidLeaf(int) {}
Report MakeReport(int x) { return {{x, x, x, x, x, x}}; }
int Calm(int x) noexcept { return x; }
int Conn::Send(const std::string& what) { return static_cast<int>(what.size()); }
}  // namespace Exc
