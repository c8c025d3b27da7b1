// Code under test for the matcher and printer tests: real bodies whose
// results a mock's answer cannot be mistaken for.
#include "cut/matchers.h"

namespace Matchers {
int Score(int level, const std::string& name, double weight) {
  return level * 1000 + static_cast<int>(name.size()) + static_cast<int>(weight * 10);
}
int Store(const char* key, int* slot) { return key[0] + *slot; }
bool Enable(bool on, int mask) { return on && mask != 0; }
int Both(bool a, bool b) { return 10 + a + 2 * b; }
int Total(const std::vector<int>& values) {
  int t = 0;
  for (int v : values) t += v;
  return t + 100000;
}
void PrintTo(const Color& c, std::ostream* os) {
  *os << "rgb(" << c.r << "," << c.g << "," << c.b << ")";
}
std::ostream& operator<<(std::ostream& os, const Money& m) {
  return os << "$" << m.cents / 100 << "." << (m.cents % 100 < 10 ? "0" : "") << m.cents % 100;
}
int Paint(const Color& c) { return -c.r; }
int Pay(const Money& m) { return static_cast<int>(-m.cents); }
int Names(const std::map<std::string, int>& m) { return -static_cast<int>(m.size()); }
int Pair(const std::pair<int, std::string>& p) { return -p.first; }
int Tuple(const std::tuple<int, char, bool>& t) { return -std::get<0>(t); }
int Maybe(const std::optional<int>& o) { return o ? -*o : -1; }
int Owned(const std::unique_ptr<int>& p) { return p ? -*p : -1; }
int Shared(const std::shared_ptr<std::string>& p) { return p ? -static_cast<int>(p->size()) : -1; }
}  // namespace Matchers
