// Code under test for the fuzz target: one function per family of argument
// types that matching and message printing treat differently.
#ifndef MOCKITNOW_TESTS_FUZZ_FUZZ_CUT_H_
#define MOCKITNOW_TESTS_FUZZ_FUZZ_CUT_H_

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace Fz {
struct Blob {
  unsigned char bytes[12];
  bool operator==(const Blob& o) const;
};
int Num(int i, double d, char c, unsigned long long u);
int Text(const std::string& s, const char* cs, std::string_view sv);
int Seq(const std::vector<int>& v, const std::pair<int, std::string>& p,
        std::optional<double> o);
int Raw(const Blob& b, float f);
}  // namespace Fz

#endif  // MOCKITNOW_TESTS_FUZZ_FUZZ_CUT_H_
