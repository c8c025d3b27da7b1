// Code under test for tests/test_inlined.cpp: a small external function
// called by a caller in its own file (built KEEP_INLINING, so an optimising
// compiler inlines it there), and one that is never inlined. inl:: is built
// at the build type's optimisation, inl_o2:: always at -O2.
#ifndef MOCKITNOW_TESTS_CUT_INLINED_H_
#define MOCKITNOW_TESTS_CUT_INLINED_H_

namespace inl {
int Helper(const char* s);
int Api(const char* s);  // 2 * Helper(s), at inlined.cpp:kApiCallLine
int Kept(int x);         // noinline
int UsesKept(int x);     // 2 * Kept(x)
constexpr int kApiCallLine = 8;
}  // namespace inl

namespace inl_nodebug {  // inlined_nodebug.cpp: built -g0
int Plain(int x);         // x + 1
}  // namespace inl_nodebug

namespace inl_o2 {
int Helper(const char* s);
int Api(const char* s);  // 2 * Helper(s), at inlined_o2.cpp:kApiCallLine
int Kept(int x);
int UsesKept(int x);
constexpr int kApiCallLine = 8;
// A member inlined into a member of its class (DW_AT_specification).
struct Meter {
  int Step(const char* s);
  int Twice(const char* s);  // Step(s) + Step(s + 1), at inlined_o2.cpp:kTwiceCallLine
};
constexpr int kTwiceCallLine = 13;
}  // namespace inl_o2

#endif  // MOCKITNOW_TESTS_CUT_INLINED_H_
