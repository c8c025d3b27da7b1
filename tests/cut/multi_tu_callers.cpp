#include "cut/multi_tu.h"

namespace Shop {
int Total(const std::string& a, const std::string& b) {
  int pa = Price(a);
  return pa + Price(b);
}
}  // namespace Shop
