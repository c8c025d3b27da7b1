#include "cut/direct_api.h"

namespace Store {
namespace {
int g_notified = 0;
}
int Lookup(int key, const std::string& table) { return table == "main" ? key * 2 : -1; }
bool Fetch(int id, std::string* out) {
  if (id < 0) return false;
  *out = "item-" + std::to_string(id);
  return true;
}
void Notify(int) { ++g_notified; }
int Notified() { return g_notified; }
double Price(int id) { return id * 1.5; }
}  // namespace Store

int Cache::Get(int key) const { return key + 1000; }
void Cache::Put(int, int) {}
