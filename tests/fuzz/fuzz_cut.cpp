// Bodies of the fuzz target's code under test; only their mocks are called.
#include "fuzz_cut.h"

#include <cstring>

namespace Fz {
bool Blob::operator==(const Blob& o) const {
  return std::memcmp(bytes, o.bytes, sizeof bytes) == 0;
}
int Num(int i, double, char c, unsigned long long u) { return i + c + static_cast<int>(u); }
int Text(const std::string& s, const char* cs, std::string_view sv) {
  return static_cast<int>(s.size() + std::strlen(cs) + sv.size());
}
int Seq(const std::vector<int>& v, const std::pair<int, std::string>& p,
        std::optional<double> o) {
  return static_cast<int>(v.size()) + p.first + (o ? 1 : 0);
}
int Raw(const Blob& b, float) { return b.bytes[0]; }
}  // namespace Fz
