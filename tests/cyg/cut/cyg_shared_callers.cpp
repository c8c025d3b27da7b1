// Callers inside the shared library, in another TU than the callees.
#include "cut/cyg_shared.h"

namespace CygShared {
int ScaleTwice(int x) { return Scale(x, 2) + Scale(x, 3); }
std::size_t LabelLength(const std::string& s) { return Label(s).size(); }
}  // namespace CygShared
