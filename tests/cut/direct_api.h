// Code under test for test_direct_api: a small "store" with a legacy API.
#ifndef MOCKITNOW_TESTS_CUT_DIRECT_API_H_
#define MOCKITNOW_TESTS_CUT_DIRECT_API_H_

#include <string>
#include <vector>

namespace Store {
int Lookup(int key, const std::string& table);  // key * 2 in "main", else -1
bool Fetch(int id, std::string* out);           // "item-<id>", false for id < 0
void Notify(int event);                         // counts events
int Notified();                                 // how many Notify() calls ran for real
double Price(int id);                           // id * 1.5
}  // namespace Store

class Cache {
 public:
  int Get(int key) const;  // key + 1000
  void Put(int key, int value);
};

namespace StoreCallers {
int LookupAll(const std::vector<int>& keys, const std::string& table);  // sum
std::string FetchOr(int id, const std::string& fallback);
void NotifyN(int n);                          // Notify(0..n-1)
int CachedOrLookup(const Cache& c, int key);  // c.Get(key), or Lookup if < 0
}  // namespace StoreCallers

#endif  // MOCKITNOW_TESTS_CUT_DIRECT_API_H_
