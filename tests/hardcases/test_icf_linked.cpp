// Identical code folding done by the linker (gold --icf=all; see
// CMakeLists.txt): IcfLinkA and IcfLinkB are one address in this executable.
// Registering both would let one mock answer for the other, so the second
// REGISTER is refused with a message that names the cause and the rule.
#include <cstdio>

#include "cut/hazards.h"
#include "test_support.h"

using mockitnow_test::Contains;
using mockitnow_test::UsageMessage;

TEST(HardcasesIcfLinked, TheLinkerFoldedTheFunctions) {
  // The precondition of this file: if it fails, gold stopped folding and
  // the tests below lost their case.
  // Through volatile: clang folds `&A == &B` of distinct functions to false
  // at compile time, whatever the linker does.
  int (*volatile a)(int) = &hz::IcfLinkA;
  int (*volatile b)(int) = &hz::IcfLinkB;
  ASSERT_EQ(reinterpret_cast<void*>(a), reinterpret_cast<void*>(b));
}

TEST(HardcasesIcfLinked, RegisteringTheSecondFoldedFunctionIsRefused) {
  MockItNow::Mocker mocker;
  REGISTER(hz::IcfLinkA).DefaultReturn(-5);
  const std::string m = UsageMessage([] { REGISTER(hz::IcfLinkB).DefaultReturn(-6); });
  std::printf("[ hardcases ] ICF by the linker: %s\n", m.c_str());
  EXPECT_TRUE(Contains(m, "hz::IcfLinkB")) << m;
  EXPECT_TRUE(Contains(m, "is the same code as hz::IcfLinkA")) << m;
  EXPECT_TRUE(Contains(m, "identical code folding")) << m;
  EXPECT_TRUE(Contains(m, "--icf")) << m;
  RECORD {}
  REPLAY { EXPECT_EQ(hz::IcfLinkA(1), -5); }  // the first registration stands
}

TEST(HardcasesIcfLinked, RegisteringOneFoldedFunctionMocksBothAddresses) {
  // What the refusal protects against: B's callers reach A's mock, since
  // they are one function. A test that registers only one sees this.
  MockItNow::Mocker mocker;
  REGISTER(hz::IcfLinkA).DefaultReturn(-5);
  RECORD {}
  int (*volatile b)(int) = &hz::IcfLinkB;
  REPLAY { EXPECT_EQ(b(1), -5); }
}

TEST(HardcasesIcfLinked, RegisteringTheSameFunctionTwiceIsStillReportedAsTwice) {
  mockitnow_test::CollectFailures failures;
  MockItNow::Mocker mocker;
  REGISTER(hz::IcfLinkA).DefaultReturn(-5);
  REGISTER(hz::IcfLinkA);  // same name: a plain double registration
  ASSERT_EQ(failures.failures.size(), 1u) << failures.All();
  EXPECT_TRUE(Contains(failures.failures[0].message, "is registered twice"))
      << failures.All();
  RECORD {}
  REPLAY {}
}
