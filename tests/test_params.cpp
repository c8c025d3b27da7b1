// Parameters: by value (every integer width), pointer, reference, const
// reference, rvalue reference, move-only and non-trivial by value, structs
// in registers and in memory, out-parameters, and more arguments than there
// are argument registers.
#include <memory>
#include <string>

#include "cut/params.h"
#include "test_support.h"

using mockitnow_test::CollectFailures;
using mockitnow_test::Contains;
using Kind = MockItNow::Failure::Kind;

namespace {
const Block kBlock10{{10, 11, 12, 13, 14, 15}};
}  // namespace

// ---- by value ------------------------------------------------------------------

TEST(ParamsByValue, EveryIntegerWidthIsMatched) {
  MockItNow::Mocker mocker;
  REGISTER(Par::Widths);
  RECORD {
    EXPECT_RETURN(Par::Widths(-1, 255, -300, 60000, -70000, 4000000000u, -5000000000000LL, true),
                  5L);
  }
  REPLAY { EXPECT_EQ(ParCallers::Widths(), 5); }
}

TEST(ParamsByValue, AMismatchNamesTheArgument) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Par::Widths);
    RECORD {
      EXPECT_RETURN(Par::Widths(-1, 255, -300, 60000, -70000, 4000000000u, -5000000000001LL, true),
                    5L);
    }
    REPLAY { ParCallers::Widths(); }
  }
  ASSERT_TRUE(c.Has(Kind::kWrongArguments)) << c.All();
  EXPECT_TRUE(Contains(c.failures[0].message,
                       "argument 6 is -5000000000000, expected -5000000000001"))
      << c.All();
}

TEST(ParamsByValue, SmallStructInOneRegister) {
  MockItNow::Mocker mocker;
  REGISTER(Par::Manhattan);
  RECORD { EXPECT_RETURN(Par::Manhattan(Point{3, -4}), 100); }
  REPLAY { EXPECT_EQ(ParCallers::ManhattanOf(3, -4), 100); }
}

TEST(ParamsByValue, StructOfTwoDoublesInSseRegisters) {
  MockItNow::Mocker mocker;
  REGISTER(Par::Width);
  RECORD { EXPECT_RETURN(Par::Width(Span{1.5, 2.5}), -1.0); }
  REPLAY { EXPECT_EQ(ParCallers::WidthOf(1.5, 2.5), -1.0); }
}

TEST(ParamsByValue, LargeStructInMemory) {
  MockItNow::Mocker mocker;
  REGISTER(Par::BlockSum);
  RECORD { EXPECT_RETURN(Par::BlockSum(kBlock10), 7L); }
  REPLAY { EXPECT_EQ(ParCallers::BlockSumOf(10), 7); }
}

TEST(ParamsByValue, LargeStructMismatchIsDetected) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Par::BlockSum);
    RECORD { EXPECT_RETURN(Par::BlockSum(kBlock10), 7L); }
    REPLAY { ParCallers::BlockSumOf(11); }
  }
  EXPECT_TRUE(c.Has(Kind::kWrongArguments)) << c.All();
}

TEST(ParamsByValue, LargeStructCallThrough) {
  MockItNow::Mocker mocker;
  REGISTER(Par::BlockSum);
  RECORD { EXPECT_CALL_THROUGH(Par::BlockSum(kBlock10)); }
  REPLAY { EXPECT_EQ(ParCallers::BlockSumOf(10), 75); }
}

TEST(ParamsByValue, NonTrivialObjectIsDestroyedExactlyOnce) {
  const int alive = Tracked::alive;
  {
    MockItNow::Mocker mocker;
    REGISTER(Par::TrackedId);
    RECORD { EXPECT_RETURN(Par::TrackedId(Tracked(3)), 30); }
    REPLAY { EXPECT_EQ(ParCallers::TrackedOf(3), 30); }
  }
  EXPECT_EQ(Tracked::alive, alive);
}

TEST(ParamsByValue, NonTrivialObjectCallThrough) {
  const int alive = Tracked::alive;
  {
    MockItNow::Mocker mocker;
    REGISTER(Par::TrackedId);
    RECORD { EXPECT_CALL_THROUGH(Par::TrackedId(Tracked(4))); }
    REPLAY { EXPECT_EQ(ParCallers::TrackedOf(4), 4); }
  }
  EXPECT_EQ(Tracked::alive, alive);
}

// ---- pointers and references ----------------------------------------------

TEST(ParamsPointers, MatchedByAddress) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Par::Deref);
    int a = 1, b = 1;
    RECORD { EXPECT_RETURN(Par::Deref(&a), 10); }
    REPLAY {
      EXPECT_EQ(Par::Deref(&a), 10);
      Par::Deref(&b);  // same value, another object
    }
  }
  ASSERT_EQ(c.failures.size(), 1u) << c.All();
  EXPECT_EQ(c.failures[0].kind, Kind::kTooManyCalls) << c.All();
}

TEST(ParamsPointers, PredicateOnThePointee) {
  MockItNow::Mocker mocker;
  REGISTER(Par::Deref);
  RECORD {
    EXPECT_RETURN(Par::Deref(nullptr), 99).MatchArg(
        0, [](const int* p) { return p && *p == 41; }, "points at 41");
  }
  REPLAY { EXPECT_EQ(ParCallers::DerefOf(41), 99); }
}

TEST(ParamsReferences, MatchedByTheReferredValue) {
  MockItNow::Mocker mocker;
  REGISTER(Par::Bump);
  RECORD {
    int five = 5;
    Par::Bump(five);
    LAST_CALL().Times(2);
  }
  REPLAY { EXPECT_EQ(ParCallers::BumpTwice(5), 5); }  // mocked: nothing bumped
}

TEST(ParamsReferences, CallThroughWritesTheCallersVariable) {
  MockItNow::Mocker mocker;
  REGISTER(Par::Bump);
  RECORD {
    int x = 1;
    EXPECT_CALL_THROUGH(Par::Bump(x));
    int y = 2;
    EXPECT_CALL_THROUGH(Par::Bump(y));
  }
  REPLAY { EXPECT_EQ(ParCallers::BumpTwice(1), 3); }
}

TEST(ParamsReferences, ConstReferenceToString) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Par::Length);
    RECORD {
      EXPECT_RETURN(Par::Length("hello"), 99u);
      EXPECT_RETURN(Par::Length("hello"), 98u);
    }
    REPLAY {
      EXPECT_EQ(ParCallers::LengthOf("hello"), 99u);
      ParCallers::LengthOf("world");
    }
  }
  ASSERT_TRUE(c.Has(Kind::kWrongArguments)) << c.All();
  EXPECT_TRUE(Contains(c.All(), "argument 0 is \"world\", expected \"hello\"")) << c.All();
}

TEST(ParamsReferences, RvalueReference) {
  MockItNow::Mocker mocker;
  REGISTER(Par::Sink);
  RECORD { EXPECT_RETURN(Par::Sink(std::string("in")), std::string("out")); }
  REPLAY { EXPECT_EQ(ParCallers::SinkOf("in"), "out"); }
}

TEST(ParamsReferences, RvalueReferenceCanBeMovedFromByInvoke) {
  MockItNow::Mocker mocker;
  mocker.Expect(&Par::Sink, "Par::Sink").Invoke([](std::string& s) {
    std::string taken = std::move(s);
    return taken + "!";
  });
  std::string mine(40, 'm');
  EXPECT_EQ(Par::Sink(std::move(mine)), std::string(40, 'm') + "!");
  EXPECT_TRUE(mine.empty());  // moved from, as the real Sink would
}

TEST(ParamsMoveOnly, UniquePtrByValueWithAPredicate) {
  MockItNow::Mocker mocker;
  REGISTER(Par::Own);
  RECORD {
    EXPECT_RETURN(Par::Own(nullptr), 70).MatchArg(
        0, [](const std::unique_ptr<int>& p) { return p && *p == 7; }, "owns 7");
  }
  REPLAY { EXPECT_EQ(ParCallers::OwnOf(7), 70); }
}

TEST(ParamsMoveOnly, UniquePtrCallThroughHandsItToTheOriginal) {
  MockItNow::Mocker mocker;
  REGISTER(Par::Own);
  RECORD { EXPECT_CALL_THROUGH(Par::Own(nullptr)).IgnoreArg(0); }
  REPLAY { EXPECT_EQ(ParCallers::OwnOf(5), 5); }
}

TEST(ParamsMoveOnly, UniquePtrMatchedByDirectExpectation) {
  MockItNow::Mocker mocker;
  mocker.Expect(&Par::Own, "Par::Own")
      .With(MockItNow::Matches([](const std::unique_ptr<int>& p) { return p && *p > 100; }))
      .Return(1);
  mocker.Expect(&Par::Own, "Par::Own").With(MockItNow::Any).Return(2);
  EXPECT_EQ(ParCallers::OwnOf(101), 1);
  EXPECT_EQ(ParCallers::OwnOf(3), 2);
}

// ---- out-parameters ------------------------------------------------------------

TEST(ParamsOut, PointersThroughOut) {
  MockItNow::Mocker mocker;
  REGISTER(Par::Divide);
  RECORD {
    EXPECT_RETURN(Par::Divide(7, 2, MockItNow::Out(30), MockItNow::Out(4)), true);
  }
  REPLAY { EXPECT_EQ(ParCallers::DivideOr(7, 2, -9), 30004); }
}

TEST(ParamsOut, PointersThroughSetOut) {
  MockItNow::Mocker mocker;
  REGISTER(Par::Divide);
  RECORD {
    int q, r;
    EXPECT_RETURN(Par::Divide(9, 0, &q, &r), true).SetOut(2, 5).SetOut(3, 6);
  }
  REPLAY { EXPECT_EQ(ParCallers::DivideOr(9, 0, -9), 5006); }
}

TEST(ParamsOut, NullOutPointerIsReportedNotWritten) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Par::Divide);
    RECORD { EXPECT_RETURN(Par::Divide(1, 1, MockItNow::Out(1), MockItNow::Out(2)), true); }
    REPLAY { EXPECT_TRUE(Par::Divide(1, 1, nullptr, nullptr)); }
  }
  ASSERT_EQ(c.failures.size(), 2u) << c.All();
  EXPECT_TRUE(Contains(c.failures[0].message, "out-parameter 2 of Par::Divide")) << c.All();
  EXPECT_TRUE(Contains(c.failures[0].message, "is null in this call")) << c.All();
}

TEST(ParamsOut, ReferencesThroughOut) {
  MockItNow::Mocker mocker;
  REGISTER(Par::Split);
  RECORD {
    Par::Split("a b", MockItNow::Out(std::string("H")), MockItNow::Out(std::string("T")));
  }
  REPLAY { EXPECT_EQ(ParCallers::SplitJoin("a b"), "T|H"); }
}

TEST(ParamsOut, ReferencesThroughSetOut) {
  MockItNow::Mocker mocker;
  REGISTER(Par::Split);
  RECORD {
    std::string h, t;
    Par::Split("x y", h, t);
    LAST_CALL().SetOut(1, "head").SetOut(2, std::string("tail"));
  }
  REPLAY { EXPECT_EQ(ParCallers::SplitJoin("x y"), "tail|head"); }
}

TEST(ParamsOut, IntReferenceThroughOut) {
  MockItNow::Mocker mocker;
  REGISTER(Par::Bump);
  RECORD {
    Par::Bump(MockItNow::Out(42));
    Par::Bump(MockItNow::Out(43));
  }
  REPLAY { EXPECT_EQ(ParCallers::BumpTwice(0), 43); }
}

// ---- more arguments than registers (stack spill) ---------------------------

TEST(ParamsMany, AllEighteenArgumentsAreMatched) {
  MockItNow::Mocker mocker;
  REGISTER(Par::Many);
  RECORD {
    EXPECT_RETURN(Par::Many(1, 2, 3, 4, 5, 6, 7, 8, 0.5, 1.5, 2.5, 3.5, 4.5, 5.5, 6.5, 7.5,
                            8.5, 9.5),
                  -1.0);
  }
  REPLAY { EXPECT_EQ(ParCallers::ManyOf(0), -1.0); }
}

TEST(ParamsMany, MismatchInAStackIntegerIsNamed) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Par::Many);
    RECORD {
      EXPECT_RETURN(Par::Many(1, 2, 3, 4, 5, 6, 7, 9, 0.5, 1.5, 2.5, 3.5, 4.5, 5.5, 6.5, 7.5,
                              8.5, 9.5),
                    -1.0);
    }
    REPLAY { ParCallers::ManyOf(0); }
  }
  ASSERT_TRUE(c.Has(Kind::kWrongArguments)) << c.All();
  EXPECT_TRUE(Contains(c.All(), "argument 7 is 8, expected 9")) << c.All();
}

TEST(ParamsMany, MismatchInAStackDoubleIsNamed) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Par::Many);
    RECORD {
      EXPECT_RETURN(Par::Many(1, 2, 3, 4, 5, 6, 7, 8, 0.5, 1.5, 2.5, 3.5, 4.5, 5.5, 6.5, 7.5,
                              8.5, 9.25),
                    -1.0);
    }
    REPLAY { ParCallers::ManyOf(0); }
  }
  ASSERT_TRUE(c.Has(Kind::kWrongArguments)) << c.All();
  EXPECT_TRUE(Contains(c.All(), "argument 17 is 9.5, expected 9.25")) << c.All();
}

TEST(ParamsMany, InvokeReceivesEveryArgument) {
  const double real = ParCallers::ManyOf(3);
  MockItNow::Mocker mocker;
  mocker.Expect(&Par::Many, "Par::Many")
      .Invoke([](int i1, int i2, int i3, int i4, int i5, int i6, int i7, int i8, double d1,
                 double d2, double d3, double d4, double d5, double d6, double d7, double d8,
                 double d9, double d10) {
        return i1 * 1 + i2 * 2 + i3 * 3 + i4 * 4 + i5 * 5 + i6 * 6 + i7 * 7 + i8 * 8 +
               d1 * 11 + d2 * 12 + d3 * 13 + d4 * 14 + d5 * 15 + d6 * 16 + d7 * 17 +
               d8 * 18 + d9 * 19 + d10 * 20 + 0.25;
      });
  EXPECT_EQ(ParCallers::ManyOf(3), real + 0.25);
}

TEST(ParamsMany, CallThroughSeesTheStackArguments) {
  const double real = ParCallers::ManyOf(5);
  MockItNow::Mocker mocker;
  REGISTER(Par::Many);
  RECORD {
    EXPECT_CALL_THROUGH(Par::Many(6, 7, 8, 9, 10, 11, 12, 13, 5.5, 6.5, 7.5, 8.5, 9.5, 10.5,
                                  11.5, 12.5, 13.5, 14.5));
  }
  REPLAY { EXPECT_EQ(ParCallers::ManyOf(5), real); }
}

TEST(ParamsMany, FloatLongDoubleAndStructsOnTheStack) {
  MockItNow::Mocker mocker;
  REGISTER(Par::Mixed);
  RECORD {
    EXPECT_RETURN(Par::Mixed(1.5f, 2.25L, Block{{1, 2, 3, 4, 5, 6}}, 7, Span{8, 10}), 0.5L);
  }
  REPLAY { EXPECT_TRUE(ParCallers::MixedOf() == 0.5L); }
}

TEST(ParamsMany, LongDoubleMismatchIsDetected) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Par::Mixed);
    RECORD {
      EXPECT_RETURN(Par::Mixed(1.5f, 2.5L, Block{{1, 2, 3, 4, 5, 6}}, 7, Span{8, 10}), 0.5L);
    }
    REPLAY { ParCallers::MixedOf(); }
  }
  ASSERT_TRUE(c.Has(Kind::kWrongArguments)) << c.All();
  EXPECT_TRUE(Contains(c.All(), "argument 1 is 2.25, expected 2.5")) << c.All();
}

TEST(ParamsMany, MixedCallThrough) {
  MockItNow::Mocker mocker;
  REGISTER(Par::Mixed);
  RECORD { EXPECT_CALL_THROUGH(Par::Mixed(0, 0, Block{}, 0, Span{})).IgnoreArgs(); }
  REPLAY { EXPECT_TRUE(ParCallers::MixedOf() == 29124.0L); }
}
