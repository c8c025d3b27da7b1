// i386-only calling conventions: regparm(1..3), fastcall, stdcall, thiscall
// (free and member), sret (also combined with regparm/thiscall), long long
// in edx:eax, float/double/long double in st(0), exceptions through mocks.
//
// Each function is recorded, replayed, mocked with an exact-argument
// expectation, called through and made to throw, from callers in another
// instrumented translation unit (so at -O2 too the calls are real calls).
// On top, a raw-ABI check calls each entry from assembly with the registers
// and stack words the convention prescribes and measures what the callee
// popped: a trampoline with the wrong convention reads the wrong arguments
// or leaves esp off, and these tests fail.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "cut/i386_conventions.h"
#include "test_support.h"

#if !defined(__i386__)
#error "test_i386_conventions.cpp is for 32-bit x86 builds only"
#endif

namespace {

// ---------------------------------------------------------------------------
// Raw calls: what the callee really did with eax/ecx/edx and the stack.
struct RawResult {
  std::uint32_t eax, edx;
  std::int32_t popped;  // bytes the callee removed from the stack
};
extern "C" void mockitnow_test_rawcall(const void* fn, const std::uint32_t* words, int n,
                                       std::uint32_t eax, std::uint32_t ecx,
                                       std::uint32_t edx, RawResult* out);
// The symbol as each object format spells it (Win32: the C underscore).
#if defined(_WIN32)
#define MOCKITNOW_RAWCALL "_mockitnow_test_rawcall"
#define MOCKITNOW_RAWCALL_TYPE ".def " MOCKITNOW_RAWCALL "; .scl 3; .type 32; .endef"
#define MOCKITNOW_RAWCALL_SIZE ""
#else
#define MOCKITNOW_RAWCALL "mockitnow_test_rawcall"
#define MOCKITNOW_RAWCALL_TYPE ".type " MOCKITNOW_RAWCALL ", @function"
#define MOCKITNOW_RAWCALL_SIZE ".size " MOCKITNOW_RAWCALL ", .-" MOCKITNOW_RAWCALL
#endif
asm(R"(
        .text
        .p2align 4
)" MOCKITNOW_RAWCALL_TYPE "\n" MOCKITNOW_RAWCALL R"(:
        pushl   %ebp
        movl    %esp, %ebp
        pushl   %ebx
        pushl   %esi
        pushl   %edi
        movl    16(%ebp), %ecx          # n words
        leal    0(,%ecx,4), %eax        # their size
        movl    %esp, %edx
        subl    %eax, %edx
        andl    $-16, %edx              # esp at the call: 16-byte aligned
        addl    %eax, %edx              # esp before pushing the words
        movl    %edx, %esp
        movl    12(%ebp), %esi
1:      testl   %ecx, %ecx
        jz      2f
        decl    %ecx
        pushl   (%esi,%ecx,4)           # words[n-1] first: words[0] at (%esp)
        jmp     1b
2:      movl    %esp, %edi              # esp at the call (callee-saved reg)
        movl    20(%ebp), %eax
        movl    24(%ebp), %ecx
        movl    28(%ebp), %edx
        call    *8(%ebp)
        movl    32(%ebp), %ebx
        movl    %eax, 0(%ebx)
        movl    %edx, 4(%ebx)
        movl    %esp, %eax
        subl    %edi, %eax
        movl    %eax, 8(%ebx)           # what the callee popped
        leal    -12(%ebp), %esp
        popl    %edi
        popl    %esi
        popl    %ebx
        popl    %ebp
        ret
)" MOCKITNOW_RAWCALL_SIZE "\n");

RawResult Raw(const void* fn, std::vector<std::uint32_t> words, std::uint32_t eax = 0,
              std::uint32_t ecx = 0, std::uint32_t edx = 0) {
  RawResult r{};
  mockitnow_test_rawcall(fn, words.data(), static_cast<int>(words.size()), eax, ecx, edx,
                         &r);
  return r;
}

template <class F>
const void* Code(F f) {
  if constexpr (std::is_member_function_pointer_v<F>) {
    void* words[2];
    static_assert(sizeof(F) == sizeof words, "Itanium member pointer");
    std::memcpy(words, &f, sizeof words);
    return words[0];
  } else {
    return reinterpret_cast<const void*>(f);
  }
}

std::uint32_t U(const void* p) { return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(p)); }

// The x87 tag word: 0xffff = every register empty, the state the ABI
// requires between calls. A mock that leaves a value behind shows here.
unsigned X87Tags() {
  struct {
    std::uint16_t cw, r0, sw, r1, tw, r2;
    std::uint32_t rest[4];
  } env;
  asm volatile("fnstenv %0" : "=m"(env));
  asm volatile("fldcw %0" : : "m"(env.cw));  // fnstenv masked the exceptions
  return env.tw;
}

}  // namespace

// ---------------------------------------------------------------------------
// The same five tests for every function. SETUP declares what CALL needs;
// CALL is the direct call (RECORD); CALLER calls it from the callers TU;
// WITH are the arguments for the exact-argument expectation (`this` not
// included); V is the mocked value and REAL what the real function returns.
#define CONV_SUITE(NAME, FN, SETUP, CALL, CALLER, WITH, V, REAL)               \
  TEST(I386Conv_##NAME, RecordReplay) {                                       \
    SETUP;                                                                    \
    MockItNow::Mocker mocker;                                                 \
    REGISTER(FN);                                                             \
    RECORD { EXPECT_RETURN(CALL, V); }                                        \
    REPLAY { EXPECT_EQ(CALLER, V); }                                          \
    EXPECT_EQ(X87Tags(), 0xffffu);                                            \
  }                                                                           \
  TEST(I386Conv_##NAME, MockReturnWithExactArguments) {                       \
    SETUP;                                                                    \
    mockitnow_test::CollectFailures failures;                                 \
    {                                                                         \
      MockItNow::Mocker mocker;                                               \
      mocker.Expect(&FN, #FN).With WITH.Return(V).Times(2);                   \
      EXPECT_EQ(CALLER, V);                                                   \
      EXPECT_EQ(CALLER, V);                                                   \
      EXPECT_EQ(X87Tags(), 0xffffu);                                          \
    }                                                                         \
    EXPECT_TRUE(failures.failures.empty()) << failures.All();                 \
  }                                                                           \
  TEST(I386Conv_##NAME, CallThroughRunsTheBody) {                             \
    SETUP;                                                                    \
    MockItNow::Mocker mocker;                                                 \
    REGISTER(FN);                                                             \
    RECORD { EXPECT_CALL_THROUGH(CALL); }                                     \
    REPLAY { EXPECT_EQ(CALLER, REAL); }                                       \
    EXPECT_EQ(X87Tags(), 0xffffu);                                            \
  }                                                                           \
  TEST(I386Conv_##NAME, ThrowReachesTheCaller) {                              \
    SETUP;                                                                    \
    MockItNow::Mocker mocker;                                                 \
    REGISTER(FN);                                                             \
    RECORD { EXPECT_THROW(CALL, std::runtime_error("boom " #NAME)); }         \
    REPLAY {                                                                  \
      try {                                                                   \
        (void)(CALLER);                                                       \
        ADD_FAILURE() << "no exception";                                      \
      } catch (const std::runtime_error& e) {                                 \
        EXPECT_STREQ(e.what(), "boom " #NAME);                                \
      }                                                                       \
    }                                                                         \
    EXPECT_EQ(X87Tags(), 0xffffu);                                            \
  }                                                                           \
  TEST(I386Conv_##NAME, RestoredAfterTheMocker) {                             \
    SETUP;                                                                    \
    {                                                                         \
      MockItNow::Mocker mocker;                                               \
      REGISTER(FN).DefaultReturn(V);                                          \
      EXPECT_EQ(CALLER, V);                                                   \
    }                                                                         \
    EXPECT_EQ(CALLER, REAL);                                                  \
    EXPECT_EQ(X87Tags(), 0xffffu);                                            \
  }

#define NOSETUP (void)0

CONV_SUITE(Regparm1, Conv::Reg1, NOSETUP, Conv::Reg1(1, 2, 3), ConvCallers::Reg1(1, 2, 3),
           (1, 2, 3), 42, 123)
CONV_SUITE(Regparm2, Conv::Reg2, NOSETUP, Conv::Reg2(4, 5, 6), ConvCallers::Reg2(4, 5, 6),
           (4, 5, 6), 42, 456)
CONV_SUITE(Regparm3, Conv::Reg3, NOSETUP, Conv::Reg3(7, 8, 9), ConvCallers::Reg3(7, 8, 9),
           (7, 8, 9), 42, 789)
CONV_SUITE(Fastcall, Conv::Fast, NOSETUP, Conv::Fast(1, 5, 9), ConvCallers::Fast(1, 5, 9),
           (1, 5, 9), -3, 159)
CONV_SUITE(Stdcall, Conv::Std, NOSETUP, Conv::Std(2, 4, 6), ConvCallers::Std(2, 4, 6),
           (2, 4, 6), 17, 246)
CONV_SUITE(ThiscallFree, Conv::ThisFree, NOSETUP, Conv::ThisFree(3, 6, 9),
           ConvCallers::ThisFree(3, 6, 9), (3, 6, 9), 99, 369)
CONV_SUITE(LongLong, Conv::Wide, NOSETUP, Conv::Wide(0x123456789LL, 7),
           ConvCallers::Wide(0x123456789LL, 7), (0x123456789LL, 7), -0x7edcba987654321LL,
           0x123456789LL * 1000 + 7)
CONV_SUITE(Float, Conv::Flt, NOSETUP, Conv::Flt(1.5f, 3), ConvCallers::Flt(1.5f, 3),
           (1.5f, 3), 0.25f, 4.5f)
CONV_SUITE(Double, Conv::Dbl, NOSETUP, Conv::Dbl(2.5, 4), ConvCallers::Dbl(2.5, 4),
           (2.5, 4), -1.125, 10.0)
CONV_SUITE(LongDouble, Conv::LDbl, NOSETUP, Conv::LDbl(1.25L, 3), ConvCallers::LDbl(1.25L, 3),
           (1.25L, 3), 1e300L * 1e300L, 3.75L)
CONV_SUITE(Sret, Conv::MakeBig, NOSETUP, Conv::MakeBig(1, 2, 3), ConvCallers::MakeBig(1, 2, 3),
           (1, 2, 3), (Big{9, 8, 7}), (Big{1, 2, 3}))
CONV_SUITE(SretRegparm3, Conv::RegBig, NOSETUP, Conv::RegBig(4, 5), ConvCallers::RegBig(4, 5),
           (4, 5), (Big{-1, -2, -3}), (Big{4, 5, 9}))
CONV_SUITE(StdcallDouble, Conv::StdDbl, NOSETUP, Conv::StdDbl(0.5, 2),
           ConvCallers::StdDbl(0.5, 2), (0.5, 2), 8.0, 2.5)
CONV_SUITE(FastcallLongLong, Conv::FastWide, NOSETUP, Conv::FastWide(3, 0x100000000LL),
           ConvCallers::FastWide(3, 0x100000000LL), (3, 0x100000000LL), 5LL,
           0x100000000LL * 10 + 3)
CONV_SUITE(SretMember, Meter::Reading, Meter m; m.base = 3, m.Reading(5),
           ConvCallers::Reading(m, 5), (5), (Big{0, 1, 2}), (Big{3, 5, 15}))
CONV_SUITE(ThiscallMember, Meter::Add, Meter m; m.base = 2, m.Add(3, 4),
           ConvCallers::Add(m, 3, 4), (3, 4), 11, 234)
CONV_SUITE(FastcallMember, Meter::FastAdd, Meter m; m.base = 5, m.FastAdd(6, 7),
           ConvCallers::FastAdd(m, 6, 7), (6, 7), 12, 567)
CONV_SUITE(StdcallMember, Meter::StdAdd, Meter m; m.base = 8, m.StdAdd(1, 2),
           ConvCallers::StdAdd(m, 1, 2), (1, 2), 13, 812)
CONV_SUITE(Regparm3Member, Meter::RegAdd, Meter m; m.base = 9, m.RegAdd(8, 7),
           ConvCallers::RegAdd(m, 8, 7), (8, 7), 14, 987)
CONV_SUITE(ThiscallMemberLongDouble, Meter::Scaled, Meter m; m.base = 4, m.Scaled(0.5L),
           ConvCallers::Scaled(m, 0.5L), (0.5L), -7.5L, 2.0L)
CONV_SUITE(ThiscallMemberSret, Meter::ThisBig, Meter m; m.base = 6, m.ThisBig(2),
           ConvCallers::ThisBig(m, 2), (2), (Big{5, 5, 5}), (Big{2, 6, 12}))

// A member expectation only matches its object: `this` arrived intact.
TEST(I386Conv_Members, OnObjectSeesThisInEveryConvention) {
  Meter a, b;
  mockitnow_test::CollectFailures failures;
  {
    MockItNow::Mocker mocker;
    mocker.Expect(&Meter::Add, "Meter::Add").With(1, 1).OnObject(&a).Return(-10);
    mocker.Expect(&Meter::Add, "Meter::Add").With(1, 1).OnObject(&b).Return(-1);
    mocker.Expect(&Meter::StdAdd, "Meter::StdAdd").With(1, 1).OnObject(&a).Return(-20);
    mocker.Expect(&Meter::StdAdd, "Meter::StdAdd").With(1, 1).OnObject(&b).Return(-2);
    mocker.Expect(&Meter::RegAdd, "Meter::RegAdd").With(1, 1).OnObject(&a).Return(-30);
    mocker.Expect(&Meter::RegAdd, "Meter::RegAdd").With(1, 1).OnObject(&b).Return(-3);
    mocker.Expect(&Meter::FastAdd, "Meter::FastAdd").With(1, 1).OnObject(&a).Return(-40);
    mocker.Expect(&Meter::FastAdd, "Meter::FastAdd").With(1, 1).OnObject(&b).Return(-4);
    mocker.Expect(&Meter::Reading, "Meter::Reading").With(1).OnObject(&a).Return(Big{1, 1, 1});
    mocker.Expect(&Meter::Reading, "Meter::Reading").With(1).OnObject(&b).Return(Big{2, 2, 2});
    EXPECT_EQ(ConvCallers::Add(b, 1, 1), -1);
    EXPECT_EQ(ConvCallers::StdAdd(b, 1, 1), -2);
    EXPECT_EQ(ConvCallers::RegAdd(b, 1, 1), -3);
    EXPECT_EQ(ConvCallers::FastAdd(b, 1, 1), -4);
    EXPECT_EQ(ConvCallers::Reading(b, 1), (Big{2, 2, 2}));
    EXPECT_EQ(ConvCallers::Add(a, 1, 1), -10);
    EXPECT_EQ(ConvCallers::StdAdd(a, 1, 1), -20);
    EXPECT_EQ(ConvCallers::RegAdd(a, 1, 1), -30);
    EXPECT_EQ(ConvCallers::FastAdd(a, 1, 1), -40);
    EXPECT_EQ(ConvCallers::Reading(a, 1), (Big{1, 1, 1}));
  }
  EXPECT_TRUE(failures.failures.empty()) << failures.All();
}

// A wrong argument is reported, not silently accepted: proves the matcher
// sees the register arguments themselves.
TEST(I386Conv_Arguments, WrongRegisterArgumentIsReported) {
  mockitnow_test::CollectFailures failures;
  {
    MockItNow::Mocker mocker;
    mocker.Expect(&Conv::Reg3, "Conv::Reg3").With(7, 8, 9).Return(1);
    mocker.Expect(&Conv::Fast, "Conv::Fast").With(1, 2, 3).Return(2);
    EXPECT_NE(ConvCallers::Reg3(7, 8, 10), 1);  // ecx differs
    EXPECT_NE(ConvCallers::Fast(1, 3, 3), 2);   // edx differs
    EXPECT_EQ(ConvCallers::Reg3(7, 8, 9), 1);
    EXPECT_EQ(ConvCallers::Fast(1, 2, 3), 2);
  }
  EXPECT_TRUE(failures.Has(MockItNow::Failure::Kind::kWrongArguments)) << failures.All();
  EXPECT_NE(failures.All().find("argument 2 is 10, expected 9"), std::string::npos)
      << failures.All();
  EXPECT_NE(failures.All().find("argument 1 is 3, expected 2"), std::string::npos)
      << failures.All();
}

// Invoke receives every argument, wherever the convention put it.
TEST(I386Conv_Arguments, InvokeGetsRegisterAndStackArguments) {
  MockItNow::Mocker mocker;
  mocker.Expect(&Conv::Reg2, "Conv::Reg2").Invoke([](int a, int b, int c) {
    return a + b + c;
  });
  mocker.Expect(&Conv::FastWide, "Conv::FastWide").Invoke([](int a, long long b) {
    return b - a;
  });
  EXPECT_EQ(ConvCallers::Reg2(100, 20, 3), 123);
  EXPECT_EQ(ConvCallers::FastWide(1, 0x200000000LL), 0x1ffffffffLL);
}

// Eight x87 registers: a mock that left one value behind would overflow the
// stack within 20 calls and the sum would be NaN.
TEST(I386Conv_X87, TwentyMockedDoubleCallsKeepTheStackBalanced) {
  MockItNow::Mocker mocker;
  REGISTER(Conv::Dbl).DefaultReturn(2.5);
  EXPECT_EQ(ConvCallers::SumDbl(20), 50.0);
  EXPECT_EQ(X87Tags(), 0xffffu);
}
TEST(I386Conv_X87, TwentyCalledThroughDoubleCallsKeepTheStackBalanced) {
  MockItNow::Mocker mocker;
  REGISTER(Conv::Dbl).DefaultCallOriginal();
  EXPECT_EQ(ConvCallers::SumDbl(20), 190.0);  // sum of 0..19
  EXPECT_EQ(X87Tags(), 0xffffu);
}

// ---------------------------------------------------------------------------
// Raw ABI: the registers and stack words each convention prescribes, and
// what the callee pops, identical for the real function, its mock and the
// call-through.
struct RawCase {
  const char* name;
  std::function<void(MockItNow::Mocker&)> mock;         // mocked value: kMocked
  std::function<void(MockItNow::Mocker&)> call_through;  // runs the body
  std::function<RawResult()> call;
  std::uint32_t real, mocked;  // eax
  std::int32_t popped;
};

static Meter g_meter;
static Big g_big;

std::vector<RawCase> RawCases() {
  std::vector<RawCase> v;
  v.push_back({"Reg1", [](MockItNow::Mocker& m) { m.Expect(&Conv::Reg1).With(1, 2, 3).Return(-5); },
               [](MockItNow::Mocker& m) { m.Expect(&Conv::Reg1).With(1, 2, 3).CallOriginal(); },
               [] { return Raw(Code(&Conv::Reg1), {2, 3}, /*eax*/ 1); }, 123, U(nullptr) - 5, 0});
  v.push_back({"Reg2", [](MockItNow::Mocker& m) { m.Expect(&Conv::Reg2).With(1, 2, 3).Return(-5); },
               [](MockItNow::Mocker& m) { m.Expect(&Conv::Reg2).With(1, 2, 3).CallOriginal(); },
               [] { return Raw(Code(&Conv::Reg2), {3}, 1, 0, /*edx*/ 2); }, 123, U(nullptr) - 5, 0});
  v.push_back({"Reg3", [](MockItNow::Mocker& m) { m.Expect(&Conv::Reg3).With(1, 2, 3).Return(-5); },
               [](MockItNow::Mocker& m) { m.Expect(&Conv::Reg3).With(1, 2, 3).CallOriginal(); },
               [] { return Raw(Code(&Conv::Reg3), {}, 1, /*ecx*/ 3, /*edx*/ 2); }, 123,
               U(nullptr) - 5, 0});
  v.push_back({"Fast", [](MockItNow::Mocker& m) { m.Expect(&Conv::Fast).With(1, 2, 3).Return(-5); },
               [](MockItNow::Mocker& m) { m.Expect(&Conv::Fast).With(1, 2, 3).CallOriginal(); },
               [] { return Raw(Code(&Conv::Fast), {3}, 0, 1, 2); }, 123, U(nullptr) - 5, 4});
  v.push_back({"Std", [](MockItNow::Mocker& m) { m.Expect(&Conv::Std).With(1, 2, 3).Return(-5); },
               [](MockItNow::Mocker& m) { m.Expect(&Conv::Std).With(1, 2, 3).CallOriginal(); },
               [] { return Raw(Code(&Conv::Std), {1, 2, 3}); }, 123, U(nullptr) - 5, 12});
  v.push_back({"ThisFree",
               [](MockItNow::Mocker& m) { m.Expect(&Conv::ThisFree).With(1, 2, 3).Return(-5); },
               [](MockItNow::Mocker& m) { m.Expect(&Conv::ThisFree).With(1, 2, 3).CallOriginal(); },
               [] { return Raw(Code(&Conv::ThisFree), {2, 3}, 0, 1); }, 123, U(nullptr) - 5, 8});
  // sret: the hidden pointer is the first stack word, eax returns it, the
  // callee pops it (ret $4).
  v.push_back({"MakeBig",
               [](MockItNow::Mocker& m) { m.Expect(&Conv::MakeBig).With(1, 2, 3).Return(Big{7, 7, 7}); },
               [](MockItNow::Mocker& m) { m.Expect(&Conv::MakeBig).With(1, 2, 3).CallOriginal(); },
               [] { return Raw(Code(&Conv::MakeBig), {U(&g_big), 1, 2, 3}); }, U(&g_big), U(&g_big), 4});
  // sret + this: hidden pointer, then this.
  v.push_back({"Meter::Reading",
               [](MockItNow::Mocker& m) { m.Expect(&Meter::Reading).With(5).Return(Big{7, 7, 7}); },
               [](MockItNow::Mocker& m) { m.Expect(&Meter::Reading).With(5).CallOriginal(); },
               [] { return Raw(Code(&Meter::Reading), {U(&g_big), U(&g_meter), 5}); }, U(&g_big),
               U(&g_big), 4});
  v.push_back({"Meter::Add",
               [](MockItNow::Mocker& m) { m.Expect(&Meter::Add).With(1, 2).OnObject(&g_meter).Return(-5); },
               [](MockItNow::Mocker& m) { m.Expect(&Meter::Add).With(1, 2).CallOriginal(); },
               [] { return Raw(Code(&Meter::Add), {1, 2}, 0, U(&g_meter)); }, 712, U(nullptr) - 5, 8});
  v.push_back({"Meter::StdAdd",
               [](MockItNow::Mocker& m) { m.Expect(&Meter::StdAdd).With(1, 2).OnObject(&g_meter).Return(-5); },
               [](MockItNow::Mocker& m) { m.Expect(&Meter::StdAdd).With(1, 2).CallOriginal(); },
               [] { return Raw(Code(&Meter::StdAdd), {U(&g_meter), 1, 2}); }, 712, U(nullptr) - 5, 12});
  v.push_back({"Meter::FastAdd",
               [](MockItNow::Mocker& m) { m.Expect(&Meter::FastAdd).With(1, 2).OnObject(&g_meter).Return(-5); },
               [](MockItNow::Mocker& m) { m.Expect(&Meter::FastAdd).With(1, 2).CallOriginal(); },
               [] { return Raw(Code(&Meter::FastAdd), {2}, 0, U(&g_meter), 1); }, 712, U(nullptr) - 5, 4});
  v.push_back({"Meter::RegAdd",
               [](MockItNow::Mocker& m) { m.Expect(&Meter::RegAdd).With(1, 2).OnObject(&g_meter).Return(-5); },
               [](MockItNow::Mocker& m) { m.Expect(&Meter::RegAdd).With(1, 2).CallOriginal(); },
               [] { return Raw(Code(&Meter::RegAdd), {}, U(&g_meter), 2, 1); }, 712, U(nullptr) - 5, 0});
  return v;
}

TEST(I386Conv_RawAbi, RealMockedAndCalledThroughEntriesAgree) {
  g_meter.base = 7;
  for (const RawCase& c : RawCases()) {
    SCOPED_TRACE(c.name);
    RawResult r = c.call();
    EXPECT_EQ(r.eax, c.real) << "real";
    EXPECT_EQ(r.popped, c.popped) << "real";
    {
      mockitnow_test::CollectFailures failures;
      {
        MockItNow::Mocker mocker;
        c.mock(mocker);
        g_big = Big{};
        r = c.call();
        EXPECT_EQ(r.eax, c.mocked) << "mocked";
        EXPECT_EQ(r.popped, c.popped) << "mocked";
        if (c.mocked == U(&g_big)) {
          EXPECT_EQ(g_big, (Big{7, 7, 7})) << "mocked sret";
        }
      }
      EXPECT_TRUE(failures.failures.empty()) << failures.All();
    }
    {
      mockitnow_test::CollectFailures failures;
      {
        MockItNow::Mocker mocker;
        c.call_through(mocker);
        r = c.call();
        EXPECT_EQ(r.eax, c.real) << "call-through";
        EXPECT_EQ(r.popped, c.popped) << "call-through";
      }
      EXPECT_TRUE(failures.failures.empty()) << failures.All();
    }
  }
}

// long long: edx:eax from the real function and from the mock.
TEST(I386Conv_RawAbi, LongLongComesBackInEdxEax) {
  const long long a = 0x123456789LL;
  const std::uint32_t lo = static_cast<std::uint32_t>(a), hi = static_cast<std::uint32_t>(a >> 32);
  RawResult r = Raw(Code(&Conv::Wide), {lo, hi, 7});
  long long got = (static_cast<long long>(r.edx) << 32) | r.eax;
  EXPECT_EQ(got, a * 1000 + 7);
  EXPECT_EQ(r.popped, 0);
  MockItNow::Mocker mocker;
  mocker.Expect(&Conv::Wide).With(a, 7).Return(-0x7edcba987654321LL);
  r = Raw(Code(&Conv::Wide), {lo, hi, 7});
  got = static_cast<long long>((static_cast<unsigned long long>(r.edx) << 32) | r.eax);
  EXPECT_EQ(got, -0x7edcba987654321LL);
  EXPECT_EQ(r.popped, 0);
}
