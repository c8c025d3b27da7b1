// Code under test for the core tests: plain functions and a legacy class.
#ifndef MOCKITNOW_TESTS_CUT_BASICS_H_
#define MOCKITNOW_TESTS_CUT_BASICS_H_

#include <string>

namespace Basics {
int Add(int a, int b);
int Twice(int x);
std::string Greet(const std::string& who);
void Log(const char* message);
bool ReadSize(const std::string& path, int* width, int* height);
int Safe(int x) noexcept;
const std::string& Name();
}  // namespace Basics

class Inventory {
 public:
  bool Reserve(int item, const std::string& who);
  int Count(int item) const;
  int Release(int item);

 private:
  int stock_[8] = {5, 5, 5, 5, 5, 5, 5, 5};
};

// Callers live in another translation unit (cut/callers.cpp), so every call
// they make goes through the hook even at -O2.
namespace Callers {
int SumOfAdds(int n);                 // Add(i, i) for i in [0, n)
std::string Welcome(const std::string& who);  // Greet(who) + "!"
int ReserveTwo(Inventory& inv);       // Reserve(1, "a") + Reserve(2, "b")
int Area(const std::string& path);    // ReadSize -> w * h, or -1
int CountThenRelease(Inventory& inv, int item);
}  // namespace Callers

// Defined in cut/plain.cpp, which is NOT instrumented.
int NotInstrumented(int x);

#endif  // MOCKITNOW_TESTS_CUT_BASICS_H_
