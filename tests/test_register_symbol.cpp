// REGISTER_SYMBOL: functions with internal linkage, found by name in the
// symbol tables of the loaded modules, then mocked exactly like REGISTER's;
// and the exact text of every refusal (missing, ambiguous, inlined
// everywhere, not instrumented, a signature the debug information denies).
#include <string>

#include "cut/register_symbol.h"
#include "test_support.h"

using mockitnow_test::CollectFailures;
using mockitnow_test::Contains;
using mockitnow_test::Normalize;
using mockitnow_test::UsageMessage;
using Kind = MockItNow::Failure::Kind;

#ifndef MOCKITNOW_TEST_HAS_LIBDW
#error "tests/CMakeLists.txt defines MOCKITNOW_TEST_HAS_LIBDW (0 or 1)"
#endif
#ifndef MOCKITNOW_TEST_CYG
#error "tests/CMakeLists.txt defines MOCKITNOW_TEST_CYG (0 or 1)"
#endif

namespace {
std::string L(int line) { return std::to_string(line); }
// The message with this file's path replaced by FILE.
template <class F>
std::string Refusal(F fn) {
  return Normalize(UsageMessage(fn), __FILE__);
}
#ifdef _WIN32
const std::string kExe = "(test_register_symbol.exe)";
#else
const std::string kExe = "(test_register_symbol)";
#endif
// Where the code under test says where a symbol is.
const std::string kA = "register_symbol_a.cpp " + kExe;
const std::string kB = "register_symbol_b.cpp " + kExe;
}  // namespace

// ---- found and mocked ----------------------------------------------------

TEST(RegisterSymbol, TheFileTellsTwoStaticFunctionsOfOneNameApart) {
  MockItNow::Mocker mocker;
  auto a = REGISTER_SYMBOL(int(const char*), "register_symbol_a.cpp:parse_header");
  a.DefaultReturn(42);
  EXPECT_EQ(SymA::Header("abc"), 142);  // mocked
  EXPECT_EQ(SymB::Header("abc"), 206);  // b's runs for real
  EXPECT_EQ(a.CallCount(), 1u);
  EXPECT_EQ(a.Name(), "parse_header(char const*)");
}

TEST(RegisterSymbol, TheOtherFilesFunctionAndAPathSuffix) {
  MockItNow::Mocker mocker;
  REGISTER_SYMBOL(int(const char*), "cut/register_symbol_b.cpp:parse_header").DefaultReturn(1);
  EXPECT_EQ(SymA::Header("abc"), 103);
  EXPECT_EQ(SymB::Header("abc"), 201);
}

TEST(RegisterSymbol, AnAnonymousNamespaceFunctionByAnyTrailingPartOfItsName) {
  for (const char* name : {"checksum", "(anonymous namespace)::checksum",
                           "checksum(int)", "register_symbol_a.cpp:checksum"}) {
    SCOPED_TRACE(name);
    MockItNow::Mocker mocker;
    REGISTER_SYMBOL(int(int), name).DefaultReturn(-3);
    EXPECT_EQ(SymA::Checked(2), -3);
  }
  EXPECT_EQ(SymA::Checked(2), 15);  // restored
}

TEST(RegisterSymbol, AnAnonymousNamespaceInsideANamedOne) {
  for (const char* name : {"ns::parse", "parse", "ns::(anonymous namespace)::parse",
                           "ns :: parse ( int )", "_ZN2ns12_GLOBAL__N_15parseEi"}) {
    SCOPED_TRACE(name);
    MockItNow::Mocker mocker;
    auto parse = REGISTER_SYMBOL(int(int), name);
    parse.DefaultReturn(8);
    EXPECT_EQ(SymB::Parsed(5), 8);
    EXPECT_EQ(parse.Name(), "ns::(anonymous namespace)::parse(int)");
  }
  EXPECT_EQ(SymB::Parsed(5), 25);
}

TEST(RegisterSymbol, AStaticMemberOfAClassInAnAnonymousNamespace) {
  MockItNow::Mocker mocker;
  REGISTER_SYMBOL(int(int), "Parser::Helper").DefaultReturn(99);
  EXPECT_EQ(SymA::Helped(10), 99);
}

TEST(RegisterSymbol, AStaticMemberOfAClassOnlyItsFileDefines) {
  MockItNow::Mocker mocker;
  REGISTER_SYMBOL(int(const char*), "Tokenizer::Count").DefaultReturn(7);
  EXPECT_EQ(SymB::Counted("a b"), 7);
}

TEST(RegisterSymbol, AGlobalSymbolsFileComesFromTheDebugInformation) {
  // Tokenizer::Count has external linkage: its symbol follows no STT_FILE.
  // (A PE image's COFF table places global symbols after their file's
  // .file record too: there the symbol table alone knows the file.)
  MockItNow::Mocker mocker;
#ifdef _WIN32
  constexpr bool kFileKnown = true;
#else
  constexpr bool kFileKnown = MOCKITNOW_TEST_HAS_LIBDW;
#endif
  if (kFileKnown) {
    REGISTER_SYMBOL(int(const char*), "register_symbol_b.cpp:Tokenizer::Count")
        .DefaultReturn(3);
    EXPECT_EQ(SymB::Counted("a b"), 3);
  } else {
    std::string msg = UsageMessage(
        [] { REGISTER_SYMBOL(int(const char*), "register_symbol_b.cpp:Tokenizer::Count"); });
    EXPECT_TRUE(Contains(msg, "no function named Tokenizer::Count is in "
                              "register_symbol_b.cpp; there is:\n"
                              "  Tokenizer::Count(char const*) in an unknown file"))
        << msg;
  }
}

TEST(RegisterSymbol, AStaticFunctionOfACFile) {
  MockItNow::Mocker mocker;
  // The prefixed name, which MOCKITNOW_NO_SHORT_NAMES leaves.
  auto scale = MOCKITNOW_REGISTER_SYMBOL(int(int), "register_symbol_c.c:c_scale");
  scale.DefaultReturn(-1);
  EXPECT_EQ(sym_c_scaled(3), -1);
  EXPECT_EQ(scale.Name(), "c_scale(int)");
}

TEST(RegisterSymbol, RecordAndReplayThroughTheHandlesFunction) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    auto parse = REGISTER_SYMBOL(int(const char*), "register_symbol_a.cpp:parse_header");
    RECORD {
      EXPECT_RETURN(parse.Function()("v1"), 20);
      EXPECT_RETURN(parse.Function()("v2"), 30);
    }
    REPLAY {
      EXPECT_EQ(SymA::Header("v1"), 120);
      EXPECT_EQ(SymA::Header("v3"), 100);  // not what was recorded
    }
  }
  if (MOCKITNOW_TEST_CYG && sizeof(void*) == 8 && !MOCKITNOW_TEST_HAS_LIBDW) {
    FAIL() << "the x86-64 instrument-functions backend needs libdw";
  }
  ASSERT_EQ(c.failures.size(), 2u) << c.All();
  EXPECT_EQ(c.failures[0].kind, Kind::kWrongArguments);
  EXPECT_TRUE(Contains(c.failures[0].message,
                       "Unexpected arguments in call to parse_header(char const*)\n"
                       "    Actual: (\"v3\")\n"
                       "  Expected: (\"v2\")"))
      << c.All();
  EXPECT_EQ(c.failures[1].kind, Kind::kMissingCall);
}

TEST(RegisterSymbol, ExpectCallAndSpyShareTheRegistration) {
  MockItNow::Mocker mocker;
  auto helper = REGISTER_SYMBOL(int(int), "Parser::Helper");
  int (*fn)(int) = helper.Function();
  MOCKITNOW_EXPECT_CALL(*fn).With(4).Return(40);
  EXPECT_EQ(SymA::Helped(4), 40);
  auto spy = SPY(*fn);
  EXPECT_EQ(SymA::Helped(9), 4);  // the spy calls the original
  ASSERT_EQ(spy.CallCount(), 1u);
  EXPECT_EQ(spy.Arg<0>(0), 9);
}

TEST(RegisterSymbol, RegisteringTheSameSymbolTwiceIsReportedLikeRegister) {
  CollectFailures c;
  MockItNow::Mocker mocker;
  REGISTER_SYMBOL(int(int), "c_scale");
  REGISTER_SYMBOL(int(int), "register_symbol_c.c:c_scale");
  ASSERT_EQ(c.failures.size(), 1u) << c.All();
  EXPECT_TRUE(Contains(c.failures[0].message, "c_scale(int) is registered twice"))
      << c.All();
}

// i386 at -O1 and above: a static function whose address never escapes gets
// the compiler's own register convention; elsewhere it is an ordinary one,
// and so it is with -finstrument-functions, whose hook call takes the address.
TEST(RegisterSymbol, AStaticFunctionWithARegisterConventionIsRefusedOnI386) {
  MockItNow::Mocker mocker;
#if defined(__OPTIMIZE__)
  constexpr bool kOptimised = true;
#else
  constexpr bool kOptimised = false;
#endif
  if (sizeof(void*) == 4 && kOptimised && !MOCKITNOW_TEST_CYG) {
    ASSERT_TRUE(MOCKITNOW_TEST_HAS_LIBDW) << "the refusal needs the debug information";
    std::string msg = UsageMessage([] { REGISTER_SYMBOL(int(int, int), "regs_add"); });
    EXPECT_TRUE(Contains(msg, "regs_add(int, int) in " + kA +
                                  " receives parameter 1 in a register"))
        << msg;
    EXPECT_TRUE(Contains(msg, "take its address in its file")) << msg;
#if defined(__i386__) && !defined(__clang__)
    // gcc's convention for it is regparm(3): a signature that says so is
    // taken, and the arguments are read from eax and edx as it is called.
    EXPECT_TRUE(Contains(msg, "REGISTER_SYMBOL(int __attribute__((regparm(3)))(int)")) << msg;
    auto add = REGISTER_SYMBOL(int __attribute__((regparm(3)))(int, int), "regs_add");
    MOCKITNOW_EXPECT_CALL(*add.Function()).With(1, 2).Return(9);
    EXPECT_EQ(SymA::RegsAdd(1, 2), 9);
    auto spy = SPY(*add.Function());
    EXPECT_EQ(SymA::RegsAdd(30, 4), 34);  // the spy calls the original
    ASSERT_EQ(spy.CallCount(), 1u);
    EXPECT_EQ(spy.Arg<0>(0), 30);
    EXPECT_EQ(spy.Arg<1>(0), 4);
#endif
  } else {
    REGISTER_SYMBOL(int(int, int), "regs_add").DefaultReturn(9);
    EXPECT_EQ(SymA::RegsAdd(1, 2), 9);
  }
}

// ---- refusals: the exact text ----------------------------------------------

TEST(RegisterSymbolMessages, Missing_ListsNearNames) {
  MockItNow::Mocker mocker;
  const int line = __LINE__ + 1;
  std::string msg = Refusal([] { REGISTER_SYMBOL(int(const char*), "parse_headr"); });
  EXPECT_EQ(msg, "MockItNow: cannot register symbol \"parse_headr\" at FILE:" + L(line) +
                     ": no function of that name in the symbol tables (.symtab) of the "
                     "loaded modules (a stripped module has none; a function the compiler "
                     "inlined everywhere has no symbol either). Near names:\n"
                     "  parse_header(char const*) in " + kA + "\n"
                     "  parse_header(char const*) in " + kB);
}

TEST(RegisterSymbolMessages, Ambiguous_ListsEveryCandidateWithItsFile) {
  MockItNow::Mocker mocker;
  const int line = __LINE__ + 1;
  std::string msg = Refusal([] { REGISTER_SYMBOL(int(const char*), "parse_header"); });
  EXPECT_EQ(msg, "MockItNow: cannot register symbol \"parse_header\" at FILE:" + L(line) +
                     ": 2 functions have that name; name one as \"file.cpp:name\" or by its "
                     "full demangled name:\n"
                     "  parse_header(char const*) in " + kA + "\n"
                     "  parse_header(char const*) in " + kB);
}

TEST(RegisterSymbolMessages, NotInThatFile_ListsWhereItIs) {
  MockItNow::Mocker mocker;
  const int line = __LINE__ + 1;
  std::string msg = Refusal([] { REGISTER_SYMBOL(int(int), "register_symbol_b.cpp:checksum"); });
  EXPECT_EQ(msg, "MockItNow: cannot register symbol \"register_symbol_b.cpp:checksum\" at "
                 "FILE:" + L(line) +
                     ": no function named checksum is in register_symbol_b.cpp; there is:\n"
                     "  (anonymous namespace)::checksum(int) in " + kA);
}

TEST(RegisterSymbolMessages, InlinedEverywhere_SaysThereIsNoOutOfLineCopy) {
  EXPECT_EQ(SymInlined::Api(3), 8);
  MockItNow::Mocker mocker;
  const int line = __LINE__ + 1;
  std::string msg = Refusal([] { REGISTER_SYMBOL(int(int), "tiny_step"); });
  const std::string head = "MockItNow: cannot register symbol \"tiny_step\" at FILE:" + L(line) + ": ";
  if (MOCKITNOW_TEST_CYG) {
    // -finstrument-functions: each inlined copy passes the function's
    // address to the hook, so the compiler keeps an out-of-line copy, which
    // registers (with the inlined-copy warning).
    EXPECT_EQ(msg, "<no UsageError>");
  } else if (MOCKITNOW_TEST_HAS_LIBDW) {
    EXPECT_EQ(msg, head +
                       "the compiler inlined it into every caller and kept no out-of-line "
                       "copy, so there is no function to mock (no call reaches a hook):\n"
                       "  tiny_step (register_symbol_inlined.cpp), inlined into "
                       "SymInlined::Api(int) at register_symbol_inlined.cpp:12\n"
                       "Keep it out of line: mockitnow_instrument's default inlining policy "
                       "(without KEEP_INLINING), or mark it MOCKITNOW_MOCKABLE");
  } else {
    EXPECT_TRUE(Contains(msg, head + "no function of that name")) << msg;
  }
}

TEST(RegisterSymbolMessages, NotInstrumented_IsRegistersOwnError) {
  EXPECT_EQ(SymPlain::Api(4), 9);
  MockItNow::Mocker mocker;
  const int line = __LINE__ + 1;
  std::string msg = Refusal([] { REGISTER_SYMBOL(int(int), "plain_twice"); });
  const std::string head = "MockItNow: cannot mock plain_twice(int) (registered at FILE:" +
                           L(line) + "): ";
  EXPECT_EQ(msg.substr(0, head.size()), head) << msg;
  // REGISTER's reason for this backend.
  EXPECT_TRUE(Contains(msg, MOCKITNOW_TEST_CYG ? "does not call __cyg_profile_func_enter"
                                               : "has no hook call"))
      << msg;
  EXPECT_EQ(SymPlain::Api(4), 9);
}

TEST(RegisterSymbolMessages, EmptyName) {
  MockItNow::Mocker mocker;
  const int line = __LINE__ + 1;
  std::string msg = Refusal([] { REGISTER_SYMBOL(int(int), "register_symbol_a.cpp:"); });
  EXPECT_EQ(msg, "MockItNow: cannot register symbol \"register_symbol_a.cpp:\" at FILE:" +
                     L(line) + ": no function name given");
}

// The signature given against the debug information's (where there is one:
// without it nothing can be checked, and the registration goes ahead).
#define MOCKITNOW_TEST_SIGNATURE(sig, given, symbol, function, tail_text)                 \
  [&]() {                                                                                   \
    MockItNow::Mocker mocker;                                                               \
    const int line = __LINE__;                                                              \
    std::string msg = Refusal([] { REGISTER_SYMBOL(sig, symbol); });                        \
    if (!MOCKITNOW_TEST_HAS_LIBDW) {                                                        \
      EXPECT_EQ(msg, "<no UsageError>");                                                    \
      return;                                                                               \
    }                                                                                       \
    EXPECT_EQ(msg, "MockItNow: cannot register symbol \"" symbol "\" at FILE:" + L(line) +  \
                       ": the signature given, " given ", is not that of " + function +    \
                       ": " + tail_text);                                                   \
  }()

TEST(RegisterSymbolMessages, SignatureMismatches) {
  MOCKITNOW_TEST_SIGNATURE(int(int, int), "int(int, int)", "register_symbol_a.cpp:parse_header",
                           "parse_header(char const*) in " + kA,
                           "it takes 1 parameter, the signature given 2");
  MOCKITNOW_TEST_SIGNATURE(int(const char&), "int(char const&)",
                           "register_symbol_a.cpp:parse_header",
                           "parse_header(char const*) in " + kA,
                           "parameter 1 is char const* (a pointer), the signature given has "
                           "char const& (a reference)");
  MOCKITNOW_TEST_SIGNATURE(int(long long), "int(long long)", "ns::parse",
                           "ns::(anonymous namespace)::parse(int) in " + kB,
                           "parameter 1 is int (an integer, 4 bytes), the signature given has "
                           "long long (8 bytes)");
  MOCKITNOW_TEST_SIGNATURE(int(float), "int(float)", "ns::parse",
                           "ns::(anonymous namespace)::parse(int) in " + kB,
                           "parameter 1 is int (an integer), the signature given has float");
  MOCKITNOW_TEST_SIGNATURE(void(int), "void(int)", "c_scale",
                           "c_scale in register_symbol_c.c " + kExe,
                           "it returns int (an integer), the signature given returns void");
  MOCKITNOW_TEST_SIGNATURE(long long(int), "long long(int)", "Parser::Helper",
                           "(anonymous namespace)::Parser::Helper(int) in " + kA,
                           "it returns int (an integer, 4 bytes), the signature given returns "
                           "long long (8 bytes)");
}

TEST(RegisterSymbolMessages, ARefusedSignatureLeavesNothingRegistered) {
  MockItNow::Mocker mocker;
  std::string msg = UsageMessage(
      [] { REGISTER_SYMBOL(int(int, int), "register_symbol_a.cpp:parse_header"); });
  if (!MOCKITNOW_TEST_HAS_LIBDW) {
    EXPECT_EQ(msg, "<no UsageError>");  // nothing to check it against: registered
    return;
  }
  EXPECT_TRUE(Contains(msg, "is not that of")) << msg;
  EXPECT_EQ(SymA::Header("abc"), 103);  // runs for real
  // ... and the right signature still registers.
  REGISTER_SYMBOL(int(const char*), "register_symbol_a.cpp:parse_header").DefaultReturn(0);
  EXPECT_EQ(SymA::Header("abc"), 100);
}
