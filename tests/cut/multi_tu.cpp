#include "cut/multi_tu.h"

namespace Shop {
int Price(const std::string& item) { return 10 * static_cast<int>(item.size()); }
}  // namespace Shop
