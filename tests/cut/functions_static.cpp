#include "cut/functions.h"

namespace Static {
int Triple(int x) { return 3 * x; }
std::string Label(int x) { return "label-" + std::to_string(x); }
}  // namespace Static
