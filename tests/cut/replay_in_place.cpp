// The functions of cut/replay_in_place.h; RIP_NS names the build.
#include "cut/replay_in_place.h"

namespace RIP_NS {
namespace {
int g_logs = 0;
}
int Add(int a, int b) { return a + b; }
void Log(int level) { g_logs += level ? 1 : 0; }
int LogCount() { return g_logs; }
long long Mix(bool flag, signed char c, short s, std::uint64_t w) {
  return static_cast<long long>(w) + (flag ? 1 : 0) + c + s;
}
int Paint(Color c, const Node* n) { return static_cast<int>(c) + (n ? 1 : 0); }
const char* Name(int id) { return id ? "real" : "zero"; }
signed char Small(int x) { return static_cast<signed char>(x); }
int Strlen(const char* s) {
  int n = 0;
  while (s && s[n]) ++n;
  return n;
}
double Half(int x) { return x / 2.0; }
int Five(int a, int b, int c, int d, int e) { return a + b + c + d + e; }
int Counter::Next(int step) { return base += step; }
}  // namespace RIP_NS
