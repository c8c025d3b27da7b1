#include "cut/direct_api.h"

namespace StoreCallers {
int LookupAll(const std::vector<int>& keys, const std::string& table) {
  int s = 0;
  for (int k : keys) s += Store::Lookup(k, table);
  return s;
}
std::string FetchOr(int id, const std::string& fallback) {
  std::string out = "unset";
  return Store::Fetch(id, &out) ? out : fallback;
}
void NotifyN(int n) {
  for (int i = 0; i < n; ++i) Store::Notify(i);
}
int CachedOrLookup(const Cache& c, int key) {
  int v = c.Get(key);
  return v >= 0 ? v : Store::Lookup(key, "main");
}
}  // namespace StoreCallers
