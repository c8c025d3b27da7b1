// The real bodies of cut/api_suite.h, built with mockitnow_instrument().
#include "cut/api_suite.h"

#include <utility>

namespace Api {

struct Handle {
  int id;
};
Handle* MakeHandle(int id) { return new Handle{id}; }
int HandleId(const Handle* h) { return h ? h->id : -1; }
void FreeHandle(Handle* h) { delete h; }

int Value(int x) { return x + 1; }
int* Pointer(int* p) { return p + 1; }
int& Reference(int& r) { return r; }
std::size_t Rvalue(std::string&& s) {
  std::string taken = std::move(s);
  return taken.size();
}
Handle* Opaque(Handle* h) { return h; }
int PointerToPointer(int id, Handle** out) {
  *out = MakeHandle(id);
  return 0;
}
Callback FunctionPointer(Callback f) { return f; }
int MemberPointer(int Record::*field, const Record& r) { return r.*field; }
int StdFunction(const std::function<int(int)>& f, int x) { return f(x); }
std::size_t StringView(std::string_view s) { return s.size(); }
int Array(const int values[], int n) {
  int sum = 0;
  for (int i = 0; i < n; ++i) sum += values[i];
  return sum;
}
Color Enum(Color c) { return c; }
Flags BitField(Flags f) {
  f.level = f.level + 1;
  return f;
}
Wide OverAligned(Wide w) {
  w.v[0] *= 2;
  return w;
}
int Nodiscard(int x) { return x * 3; }
int Noexcept(int x) noexcept { return x - 1; }
namespace {
int void_total = 0;
}
void Void(int x) { void_total += x; }
int VoidTotal() { return void_total; }
const std::string& ConstRefReturn(int which) {
  static const std::string names[] = {"zero", "one", "two"};
  return names[which % 3];
}

}  // namespace Api
