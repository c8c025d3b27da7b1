// A NON-PIE executable calling an instrumented shared library. Here `&f` of
// a library function is the executable's canonical PLT stub
// (ff 25 = jmp *GOT), for the test and inside the library alike; the decoder
// must follow it through the GOT slot, which `-z now` (MockItNow's link
// option) has filled in at load time. (gcc and clang on Debian default to
// PIE, where `&f` is the function itself: test_functions.)
#include <cstring>
#include <string>

#include "cut/functions.h"
#include "test_support.h"

namespace {
const unsigned char* Bytes(const void* p) { return static_cast<const unsigned char*>(p); }
bool IsPltStub(const void* p) {
  const unsigned char* b = Bytes(p);
  if (b[0] == 0xf3 && b[1] == 0x0f && b[2] == 0x1e && b[3] == 0xfa) b += 4;  // endbr64
  if (b[0] == 0xf2) ++b;                                                    // bnd
  return b[0] == 0xff && b[1] == 0x25;
}
}  // namespace

TEST(NoPie, AddressOfALibraryFunctionIsAPltStub) {
  EXPECT_TRUE(IsPltStub(reinterpret_cast<const void*>(&Shared::Square)));
  // The library sees the same canonical address.
  EXPECT_EQ(Shared::SquareAddressInsideLibrary(), reinterpret_cast<const void*>(&Shared::Square));
}

TEST(NoPie, RegisteringThroughThePltStubMocksTheFunction) {
  MockItNow::Mocker mocker;
  REGISTER(Shared::Square);
  const int before = Shared::Calls();
  RECORD { EXPECT_RETURN(Shared::Square(3), 1000); }
  REPLAY { EXPECT_EQ(Shared::Square(3), 1000); }
  EXPECT_EQ(Shared::Calls(), before);
}

TEST(NoPie, CallsInsideTheLibraryAreMocked) {
  MockItNow::Mocker mocker;
  REGISTER(Shared::Square).DefaultReturn(5);
  REGISTER(Shared::Name).DefaultReturn(std::string("np"));
  RECORD {}
  REPLAY {
    EXPECT_EQ(Shared::SumOfSquares(4), 20);
    EXPECT_EQ(Shared::NamePlusBang(1), "np!");
  }
}

TEST(NoPie, CallThroughRunsTheLibrariesBody) {
  MockItNow::Mocker mocker;
  REGISTER(Shared::Square);
  RECORD { EXPECT_CALL_THROUGH(Shared::Square(6)); }
  REPLAY { EXPECT_EQ(Shared::Square(6), 36); }
}
