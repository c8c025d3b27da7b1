// Code under test for test_api_suite: one function per kind of parameter and
// return type a real API declares. Every public verb (REGISTER, SPY,
// MOCKITNOW_EXPECT_CALL, RECORD/REPLAY) must compile for each of them and
// mock it (the variadic refusal is a compile-fail test, compile_fail.*).
#ifndef MOCKITNOW_TESTS_CUT_API_SUITE_H_
#define MOCKITNOW_TESTS_CUT_API_SUITE_H_

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace Api {

struct Handle;  // opaque: defined only in api_suite.cpp
Handle* MakeHandle(int id);
int HandleId(const Handle* h);
void FreeHandle(Handle* h);

struct Record {
  int id;
  int size;
};
enum class Color { kRed = 1, kGreen = 2, kBlue = 3 };
struct Flags {  // bit-fields, compared member by member
  unsigned mode : 3;
  unsigned level : 5;
  bool operator==(const Flags& o) const { return mode == o.mode && level == o.level; }
};
struct alignas(32) Wide {  // over-aligned, passed and returned by value
  double v[4];
  bool operator==(const Wide& o) const {
    return v[0] == o.v[0] && v[1] == o.v[1] && v[2] == o.v[2] && v[3] == o.v[3];
  }
};
using Callback = int (*)(int);

// Each real body returns something a test can tell from a mock's answer.
int Value(int x);                                  // x + 1
int* Pointer(int* p);                              // p + 1
int& Reference(int& r);                            // r
std::size_t Rvalue(std::string&& s);               // s.size(), s moved from
Handle* Opaque(Handle* h);                         // h
int PointerToPointer(int id, Handle** out);        // *out = MakeHandle(id); 0
Callback FunctionPointer(Callback f);              // f
int MemberPointer(int Record::*field, const Record& r);  // r.*field
int StdFunction(const std::function<int(int)>& f, int x);  // f(x)
std::size_t StringView(std::string_view s);        // s.size()
int Array(const int values[], int n);              // sum of values
Color Enum(Color c);                               // c
Flags BitField(Flags f);                           // f with level + 1
Wide OverAligned(Wide w);                          // w with v[0] doubled
[[nodiscard]] int Nodiscard(int x);                // x * 3
int Noexcept(int x) noexcept;                      // x - 1
void Void(int x);                                  // adds x to VoidTotal()
int VoidTotal();
const std::string& ConstRefReturn(int which);      // a name from a table

}  // namespace Api

#endif  // MOCKITNOW_TESTS_CUT_API_SUITE_H_
