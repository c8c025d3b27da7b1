// Free functions wherever they are defined: an object of the executable, a
// static library, a shared library; and the same-TU hazard of the build rules.
#include <dlfcn.h>

#include <cstring>
#include <string>

#include "cut/functions.h"
#include "test_support.h"

extern "C" void __fentry__();  // MockItNow's thunk

using mockitnow_test::CollectFailures;
using mockitnow_test::Contains;
using Kind = MockItNow::Failure::Kind;


// ---- an instrumented object of the test executable --------------------------

TEST(FunctionsOtherTu, DirectCallIsMocked) {
  MockItNow::Mocker mocker;
  REGISTER(Tu::Scale);
  RECORD { EXPECT_RETURN(Tu::Scale(4), 7); }
  REPLAY { EXPECT_EQ(Tu::Scale(4), 7); }
}

TEST(FunctionsOtherTu, CallFromTheLibraryIsMocked) {
  MockItNow::Mocker mocker;
  REGISTER(Tu::Scale);
  RECORD { EXPECT_RETURN(Tu::Scale(2), -5); }
  REPLAY { EXPECT_EQ(FnCallers::ScalePlusOne(2), -4); }
}

TEST(FunctionsOtherTu, RealAgainAfterTheMocker) {
  {
    MockItNow::Mocker mocker;
    REGISTER(Tu::Scale).DefaultReturn(0);
    RECORD {}
    REPLAY { EXPECT_EQ(FnCallers::ScalePlusOne(9), 1); }
  }
  EXPECT_EQ(FnCallers::ScalePlusOne(9), 91);
}

// ---- a static library -------------------------------------------------------

TEST(FunctionsStaticLib, ReturnsTheRecordedValue) {
  MockItNow::Mocker mocker;
  REGISTER(Static::Label);
  RECORD { EXPECT_RETURN(Static::Label(3), std::string("mocked")); }
  REPLAY {
    EXPECT_EQ(FnCallers::Labelled(3), "[mocked]");
    EXPECT_EQ(Static::Triple(5), 15);  // not registered: real
  }
}

TEST(FunctionsStaticLib, CallThroughRunsTheLibrariesBody) {
  MockItNow::Mocker mocker;
  REGISTER(Static::Label);
  RECORD { EXPECT_CALL_THROUGH(Static::Label(12)); }
  REPLAY { EXPECT_EQ(FnCallers::Labelled(12), "[label-12]"); }
}

// ---- a shared library -------------------------------------------------------

TEST(FunctionsSharedLib, TheLibrarysHookIsMockItNowsFentry) {
  // The .so's reference to __fentry__ must bind to the executable's
  // definition, not to glibc's __fentry__@GLIBC_2.13.
  void* self = dlopen(nullptr, RTLD_NOW);
  ASSERT_NE(self, nullptr);
  void* seen = dlsym(RTLD_DEFAULT, "__fentry__");
  dlclose(self);
  ASSERT_NE(seen, nullptr) << "__fentry__ is not in the executable's dynamic symbols";
  Dl_info info{};
  ASSERT_NE(dladdr(seen, &info), 0);
  EXPECT_EQ(std::strstr(info.dli_fname, "libc.so"), nullptr) << info.dli_fname;
  EXPECT_EQ(seen, reinterpret_cast<void*>(&__fentry__));
}

TEST(FunctionsSharedLib, DirectCallIsMocked) {
  MockItNow::Mocker mocker;
  REGISTER(Shared::Square);
  const int before = Shared::Calls();
  RECORD { EXPECT_RETURN(Shared::Square(3), 1000); }
  REPLAY { EXPECT_EQ(Shared::Square(3), 1000); }
  EXPECT_EQ(Shared::Calls(), before);  // the real body never ran
}

TEST(FunctionsSharedLib, CallFromTheExecutablesLibraryIsMocked) {
  MockItNow::Mocker mocker;
  REGISTER(Shared::Square);
  RECORD { EXPECT_RETURN(Shared::Square(4), 1); }
  REPLAY { EXPECT_EQ(FnCallers::TriplePlusSquare(4), 13); }
}

TEST(FunctionsSharedLib, CallsInsideTheSharedLibraryAreMocked) {
  MockItNow::Mocker mocker;
  REGISTER(Shared::Square).DefaultReturn(5);
  REGISTER(Shared::Name);
  RECORD { EXPECT_RETURN(Shared::Name(1), std::string("so")); }
  REPLAY {
    EXPECT_EQ(Shared::SumOfSquares(4), 20);
    EXPECT_EQ(Shared::NamePlusBang(1), "so!");
  }
}

TEST(FunctionsSharedLib, CallThroughRunsTheLibrariesBody) {
  MockItNow::Mocker mocker;
  REGISTER(Shared::Square);
  const int before = Shared::Calls();
  RECORD { EXPECT_CALL_THROUGH(Shared::Square(7)); }
  REPLAY { EXPECT_EQ(Shared::Square(7), 49); }
  EXPECT_EQ(Shared::Calls(), before + 1);
}

TEST(FunctionsSharedLib, AddressFromInsideTheLibraryNamesTheSameFunction) {
  // &Shared::Square taken here may be a PLT stub (non-PIE executable) or the
  // function itself (PIE); the library's own &Square is the function. Both
  // must decode to one registration.
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Shared::Square);
    using Fn = int (*)(int);
    auto inside = reinterpret_cast<Fn>(const_cast<void*>(Shared::SquareAddressInsideLibrary()));
    mocker.Register(inside, "Shared::Square (library's address)");
    RECORD { EXPECT_RETURN(Shared::Square(2), 8); }
    REPLAY { EXPECT_EQ(inside(2), 8); }
  }
  ASSERT_EQ(c.failures.size(), 1u) << c.All();
  EXPECT_EQ(c.failures[0].kind, Kind::kUsage);
  EXPECT_TRUE(Contains(c.failures[0].message, "is registered twice")) << c.All();
}

TEST(FunctionsSharedLib, RealAgainAfterTheMocker) {
  {
    MockItNow::Mocker mocker;
    REGISTER(Shared::Square).DefaultReturn(-1);
    RECORD {}
    REPLAY { EXPECT_EQ(Shared::SumOfSquares(3), -3); }
  }
  EXPECT_EQ(Shared::SumOfSquares(3), 5);
}

// ---- the same-TU hazard (build rules) --------------------------------------

TEST(FunctionsSameTu, DirectCallOfASameTuCalleeIsMocked) {
  MockItNow::Mocker mocker;
  REGISTER(SameTu::Constant);
  RECORD { EXPECT_RETURN(SameTu::Constant(), 7); }
  REPLAY { EXPECT_EQ(SameTu::Constant(), 7); }
}

TEST(FunctionsSameTu, SameTuCallerBypassesTheMockWhenOptimised) {
  // Documented: with mockitnow_instrument(... KEEP_INLINING) (how
  // cut/functions_same_tu.cpp is built) a callee defined in its caller's TU
  // is inlined at -O2, and the inlined copy never reaches the hook. At -O0
  // the call is real. (The default policy keeps such callees out of line:
  // test_amalgam.cpp.)
  MockItNow::Mocker mocker;
  REGISTER(SameTu::Constant).DefaultReturn(7);
  RECORD {}
  REPLAY {
#ifdef __OPTIMIZE__
    EXPECT_EQ(SameTu::ConstantPlusOne(), 42);
    EXPECT_EQ(mocker.CallCount(&SameTu::Constant), 0u);
#else
    EXPECT_EQ(SameTu::ConstantPlusOne(), 8);
    EXPECT_EQ(mocker.CallCount(&SameTu::Constant), 1u);
#endif
  }
}

TEST(FunctionsSameTu, MockableCalleeIsMockedFromItsOwnTu) {
  MockItNow::Mocker mocker;
  auto mockable = REGISTER(SameTu::Mockable).DefaultReturn(7);
  RECORD {}
  REPLAY { EXPECT_EQ(SameTu::MockablePlusOne(), 8); }
  EXPECT_EQ(mockable.CallCount(), 1u);
}

