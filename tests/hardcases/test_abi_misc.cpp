// The ABI corpus (continued from test_abi.cpp, split so the
// corpus compiles in parallel): empty structs, enums, pointers and references, invisible references, noexcept and members.
// Every signature is recorded, replayed, called through and mocked
// (abi_check.h).
#include <climits>
#include <stdexcept>
#include <cstdarg>
#include <string>

#include "abi_check.h"
#include "abi_values.h"

using namespace hcabi;
using namespace hcabi_values;

// ---- empty, enum, pointers, references ----------------------------------------
TEST(HardcasesAbi, EmptyStruct) { HC_FREE(PassEmpty, Empty{}, Empty{}, 77, Empty{}); }
TEST(HardcasesAbi, EmptyStructsBetweenArgs) {
  HC_FREE(EmptyBetween, -1, Empty{}, 40, Empty{}, 2.0, Empty{});
}
TEST(HardcasesAbi, EnumClassShort) { HC_FREE(PassEnum, Color::kGreen, Color::kRed, Color::kBlue); }
TEST(HardcasesAbi, PointersAndReferences) {
  static int cell[2] = {1, 2};
  const int c = 5;
  int r = 10;
  HC_FREE(PassPointers, &cell[0], &cell[1], c, r);
}
TEST(HardcasesAbi, FunctionPointer) { HC_FREE(PassFnPtr, -1, &Triple, 14); }
#if defined(__SIZEOF_INT128__)
TEST(HardcasesAbi, Int128) {
  HC_FREE(PassInt128, static_cast<__int128>(-1), static_cast<__int128>(1) << 100, 3LL,
          static_cast<__int128>(-12345));
}
#endif

// ---- invisible references ---------------------------------------------------
TEST(HardcasesAbi, NonTriviallyCopyable) {
  HC_FREE(PassNonTrivial, NonTrivial("mocked", -1), NonTrivial("arg", 3), 4);
}
TEST(HardcasesAbi, NonTrivialDestructor) {
  WithDtor a, b;
  a.v = 3, b.v = 4;
  HC_FREE(PassWithDtor, -5, a, b);
}
TEST(HardcasesAbi, Strings) {
  HC_FREE(PassStrings, std::string("mocked"), std::string("left"), std::string("right"));
}

// ---- noexcept, members ------------------------------------------------------
TEST(HardcasesAbi, Noexcept) { HC_FREE(NoexceptFn, -9LL, 40LL, 2.0); }
TEST(HardcasesAbi, MemberSretConst) {
  Widget w(7);
  HC_MEMBER(Widget::Make, w, s32(-1), 3);
}
TEST(HardcasesAbi, MemberSmallStruct) {
  Widget w(3);
  HC_MEMBER(Widget::Pair, w, (DI{-1, -1}), 1.5, 8);
}
TEST(HardcasesAbi, MemberLongDouble) {
  Widget w(5);
  HC_MEMBER(Widget::Scale, w, -2.0L, 1.0L / 3);
}
TEST(HardcasesAbi, MemberNonTrivialSret) {
  Widget w(11);
  HC_MEMBER(Widget::Named, w, NonTrivial("mocked", 0), std::string("n"));
}
