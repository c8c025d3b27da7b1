#include "cut/spy.h"

namespace Audit {
namespace {
int g_writes = 0;
}
bool Write(const std::string&, int level) {
  ++g_writes;
  return level > 0;
}
int Writes() { return g_writes; }
void Fill(int seed, int* out) { *out = seed * 3; }
int Take(std::unique_ptr<int> p) { return *p; }
double Scale(double x, float f) { return x * f; }
}  // namespace Audit

int Journal::Append(const std::string&) { return ++lines_; }
