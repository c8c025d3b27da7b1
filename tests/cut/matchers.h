// Code under test for the matcher and printer tests (test_matchers.cpp,
// test_printers.cpp, printers_plain.cpp): functions whose arguments are of
// the kinds gMock matchers and gtest printers are about.
#ifndef MOCKITNOW_TESTS_CUT_MATCHERS_H_
#define MOCKITNOW_TESTS_CUT_MATCHERS_H_

#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <tuple>
#include <vector>

namespace Matchers {
int Score(int level, const std::string& name, double weight);
int Store(const char* key, int* slot);
bool Enable(bool on, int mask);
int Both(bool a, bool b);
int Total(const std::vector<int>& values);

// A type taught to Google Test with PrintTo, and one with operator<<.
struct Color {
  int r, g, b;
  bool operator==(const Color& o) const { return r == o.r && g == o.g && b == o.b; }
};
void PrintTo(const Color& c, std::ostream* os);
struct Money {
  long cents;
  bool operator==(const Money& o) const { return cents == o.cents; }
};
std::ostream& operator<<(std::ostream& os, const Money& m);

int Paint(const Color& c);
int Pay(const Money& m);
int Names(const std::map<std::string, int>& m);
int Pair(const std::pair<int, std::string>& p);
int Tuple(const std::tuple<int, char, bool>& t);
int Maybe(const std::optional<int>& o);
int Owned(const std::unique_ptr<int>& p);
int Shared(const std::shared_ptr<std::string>& p);
}  // namespace Matchers

// Callers in another translation unit, as the code that uses them would be.
namespace MatcherCallers {
int ScoreOf(int level, const std::string& name);  // Score(level, name, 0.5)
int Keep(const char* key, int value);               // Store(key, &value)
}  // namespace MatcherCallers

#endif  // MOCKITNOW_TESTS_CUT_MATCHERS_H_
