// Return types: every class the x86-64 SysV ABI distinguishes (integer
// widths, bool, enums, pointers, references, x87 and SSE floating point,
// small structs in registers, large structs through sret, move-only types).
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include "cut/returns.h"
#include "test_support.h"

using mockitnow_test::CollectFailures;
using mockitnow_test::Contains;
using Kind = MockItNow::Failure::Kind;


TEST(ReturnsVoid, IsNotExecuted) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::Void);
  const int before = Ret::g_void_calls;
  RECORD {
    Ret::Void(1);
    Ret::Void(1);
  }
  REPLAY { EXPECT_EQ(RetCallers::VoidTwice(1), before); }
}

TEST(ReturnsVoid, CallThroughRunsIt) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::Void);
  const int before = Ret::g_void_calls;
  RECORD {
    EXPECT_CALL_THROUGH(Ret::Void(2));
    Ret::Void(2);
  }
  REPLAY { EXPECT_EQ(RetCallers::VoidTwice(2), before + 1); }
}

// One test per integer width, with the extreme values that expose a wrong
// sign or zero extension.
#define MOCKITNOW_INT_RETURN_TEST(Name, Fn, Type, Lo, Hi)  \
  TEST(ReturnsIntegers, Name) {                           \
    MockItNow::Mocker mocker;                             \
    REGISTER(Ret::Fn);                                    \
    RECORD {                                              \
      EXPECT_RETURN(Ret::Fn(), static_cast<Type>(Lo));    \
      EXPECT_RETURN(Ret::Fn(), static_cast<Type>(Hi));    \
    }                                                     \
    REPLAY {                                              \
      Type lo = Ret::Fn();                                \
      Type hi = Ret::Fn();                                \
      EXPECT_EQ(lo, static_cast<Type>(Lo));               \
      EXPECT_EQ(hi, static_cast<Type>(Hi));               \
      EXPECT_EQ(static_cast<long long>(lo), static_cast<long long>(static_cast<Type>(Lo))); \
    }                                                     \
  }
MOCKITNOW_INT_RETURN_TEST(Int8, I8, std::int8_t, INT8_MIN, INT8_MAX)
MOCKITNOW_INT_RETURN_TEST(UInt8, U8, std::uint8_t, 0, UINT8_MAX)
MOCKITNOW_INT_RETURN_TEST(Int16, I16, std::int16_t, INT16_MIN, INT16_MAX)
MOCKITNOW_INT_RETURN_TEST(UInt16, U16, std::uint16_t, 1, UINT16_MAX)
MOCKITNOW_INT_RETURN_TEST(Int32, I32, std::int32_t, INT32_MIN, INT32_MAX)
MOCKITNOW_INT_RETURN_TEST(UInt32, U32, std::uint32_t, 2, UINT32_MAX)
MOCKITNOW_INT_RETURN_TEST(Int64, I64, std::int64_t, INT64_MIN, INT64_MAX)
MOCKITNOW_INT_RETURN_TEST(UInt64, U64, std::uint64_t, 3, UINT64_MAX)
MOCKITNOW_INT_RETURN_TEST(Char, Char, char, 'A', '\x7f')
#undef MOCKITNOW_INT_RETURN_TEST

TEST(ReturnsIntegers, AllWidthsThroughACompiledCaller) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::I8);
  REGISTER(Ret::U8);
  REGISTER(Ret::I16);
  REGISTER(Ret::U16);
  REGISTER(Ret::I32);
  REGISTER(Ret::U32);
  REGISTER(Ret::I64);
  REGISTER(Ret::U64);
  RECORD {
    EXPECT_RETURN(Ret::I8(), std::int8_t{-1});
    EXPECT_RETURN(Ret::U8(), std::uint8_t{255});
    EXPECT_RETURN(Ret::I16(), std::int16_t{-1});
    EXPECT_RETURN(Ret::U16(), std::uint16_t{65535});
    EXPECT_RETURN(Ret::I32(), -1);
    EXPECT_RETURN(Ret::U32(), 0xffffffffu);
    EXPECT_RETURN(Ret::I64(), -(std::int64_t{1} << 40));
    EXPECT_RETURN(Ret::U64(), std::uint64_t{1} << 41);
  }
  // As SumOfInts adds them: each converted to long (32 bits on i386).
  const long expected = -1 + 255 - 1 + 65535 - 1 + static_cast<long>(0xffffffffu) +
                        static_cast<long>(-(std::int64_t{1} << 40)) +
                        static_cast<long>(std::int64_t{1} << 41);
  REPLAY { EXPECT_EQ(RetCallers::SumOfInts(), expected); }
}

#ifdef __SIZEOF_INT128__  // the type exists on x86-64 only
TEST(ReturnsIntegers, Int128InRaxAndRdx) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::I128);
  const __int128 big = (static_cast<__int128>(0x123456789abcdefLL) << 64) | 0xfedcba9876543210ULL;
  RECORD { EXPECT_RETURN(Ret::I128(), big); }
  REPLAY { EXPECT_TRUE(RetCallers::I128Plus1() == big + 1); }
}
#endif

TEST(ReturnsIntegers, DefaultReturnConvertsAnIntLiteral) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::U64).DefaultReturn(5);
  REGISTER(Ret::I8).DefaultReturn(-3);
  RECORD {}
  REPLAY {
    EXPECT_EQ(Ret::U64(), 5u);
    EXPECT_EQ(Ret::I8(), -3);
  }
}

TEST(ReturnsIntegers, WrongReturnTypeIsAClearError) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Ret::I32);
    RECORD {
      Ret::I32();
      LAST_CALL().Return(std::string("nope"));  // the untyped handle: checked at run time
    }
    REPLAY { Ret::I32(); }
  }
  ASSERT_EQ(c.failures.size(), 1u) << c.All();
  EXPECT_EQ(c.failures[0].kind, Kind::kUsage);
  EXPECT_TRUE(Contains(c.failures[0].message, "has type std::string but Ret::I32() returns int"))
      << c.All();
}

TEST(ReturnsBool, BothValues) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::True);
  REGISTER(Ret::False);
  RECORD {
    EXPECT_RETURN(Ret::True(), false);
    EXPECT_RETURN(Ret::True(), true);
    EXPECT_RETURN(Ret::False(), false);
  }
  REPLAY {
    EXPECT_FALSE(RetCallers::And());
    EXPECT_TRUE(RetCallers::And());
  }
}

TEST(ReturnsBool, BareRecordedCallReturnsFalse) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::True);
  RECORD { Ret::True(); }
  REPLAY { EXPECT_FALSE(Ret::True()); }
}

TEST(ReturnsEnums, PlainScopedAndWide) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::PlainEnum);
  REGISTER(Ret::ScopedEnum);
  REGISTER(Ret::WideEnum);
  RECORD {
    EXPECT_RETURN(Ret::PlainEnum(), kBlue);
    EXPECT_RETURN(Ret::ScopedEnum(), Level::kHigh);
    EXPECT_RETURN(Ret::WideEnum(), Big::kHuge);
    EXPECT_RETURN(Ret::PlainEnum(), kGreen);
    EXPECT_RETURN(Ret::ScopedEnum(), Level::kHigh);
    EXPECT_RETURN(Ret::WideEnum(), Big::kSmall);
  }
  REPLAY {
    EXPECT_EQ(Ret::PlainEnum(), kBlue);
    EXPECT_EQ(Ret::ScopedEnum(), Level::kHigh);
    EXPECT_EQ(Ret::WideEnum(), Big::kHuge);
    EXPECT_EQ(RetCallers::EnumSum(), 2 + 250 - 1);
  }
}

TEST(ReturnsEnums, DefaultReturnOfAnEnum) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::ScopedEnum).DefaultReturn(Level::kHigh);
  RECORD {}
  REPLAY { EXPECT_EQ(Ret::ScopedEnum(), Level::kHigh); }
}

TEST(ReturnsPointers, ReturnsTheTestsObject) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::Pointer);
  int mine = 1234;
  RECORD {
    EXPECT_RETURN(Ret::Pointer(), &mine);
    EXPECT_RETURN(Ret::Pointer(), &mine);
  }
  REPLAY {
    EXPECT_EQ(Ret::Pointer(), &mine);
    EXPECT_EQ(RetCallers::Deref(), 1234);
  }
}

TEST(ReturnsPointers, NullPointer) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::Pointer);
  RECORD { EXPECT_RETURN(Ret::Pointer(), nullptr); }
  REPLAY { EXPECT_EQ(Ret::Pointer(), nullptr); }
}

TEST(ReturnsPointers, CString) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::CString);
  static const char kText[] = "mocked";
  RECORD { EXPECT_RETURN(Ret::CString(), kText); }
  REPLAY { EXPECT_EQ(Ret::CString(), kText); }
}

TEST(ReturnsReferences, LvalueReferenceIsTheTestsObject) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::Ref);
  int mine = 0;
  RECORD {
    EXPECT_RETURN(Ret::Ref(), mine);
    EXPECT_RETURN(Ret::Ref(), mine);
  }
  REPLAY {
    EXPECT_EQ(&Ret::Ref(), &mine);
    RetCallers::StoreThroughRef(77);
  }
  EXPECT_EQ(mine, 77);
}

TEST(ReturnsReferences, LvalueReferenceToATemporaryIsKeptAlive) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::Ref);
  RECORD { EXPECT_RETURN(Ret::Ref(), 5).Times(2); }
  REPLAY {
    int& first = Ret::Ref();
    EXPECT_EQ(first, 5);
    first = 6;
    EXPECT_EQ(&Ret::Ref(), &first);  // the same kept copy
  }
}

TEST(ReturnsReferences, ConstReferenceIsTheTestsObject) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::ConstRef);
  const std::string mine = "seven!!";
  RECORD {
    EXPECT_RETURN(Ret::ConstRef(), mine);
    EXPECT_RETURN(Ret::ConstRef(), mine);
  }
  REPLAY {
    EXPECT_EQ(&Ret::ConstRef(), &mine);
    EXPECT_EQ(RetCallers::ConstRefLength(), 7u);
  }
}

TEST(ReturnsReferences, ConstReferenceToATemporary) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::ConstRef);
  RECORD { EXPECT_RETURN(Ret::ConstRef(), std::string(100, 'x')); }
  REPLAY { EXPECT_EQ(RetCallers::ConstRefLength(), 100u); }
}

// A handle's Return after Times() takes the value type-erased; for a
// reference return the expectation keeps its own copy (issue 13: it pointed
// into a destroyed temporary: a wrong int, a crash for std::string).
TEST(ReturnsReferences, UntypedReturnOfAConstReferenceOwnsItsCopy) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::ConstRef);
  RECORD {
    EXPECT_RETURN(Ret::ConstRef(), std::string("first")).Times(2).Return(
        std::string(64, 'y'));
  }
  REPLAY {
    EXPECT_EQ(Ret::ConstRef(), std::string(64, 'y'));
    EXPECT_EQ(RetCallers::ConstRefLength(), 64u);
  }
}

TEST(ReturnsReferences, UntypedReturnOfAnIntReferenceOwnsItsCopy) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::Ref);
  RECORD {
    EXPECT_RETURN(Ret::Ref(), 1).Times(1).Return(5);
    EXPECT_RETURN(Ret::Ref(), 1).Times(1).Return(7L);  // converted, then kept
  }
  REPLAY {
    int& first = Ret::Ref();
    int& second = Ret::Ref();
    EXPECT_EQ(first, 5);
    EXPECT_EQ(second, 7);
    EXPECT_NE(&first, &second);
  }
}

TEST(ReturnsReferences, ABareRecordedCallNamesTheReferenceType) {
  CollectFailures c;  // the aborted call is then missing in REPLAY
  MockItNow::Mocker mocker;
  REGISTER(Ret::ConstRef);
  std::string message;
  RECORD {
    try {
      Ret::ConstRef();
    } catch (const MockItNow::UsageError& e) {
      message = e.what();
    }
  }
  EXPECT_TRUE(Contains(message, "Ret::ConstRef() returns std::string const&, which a "
                                "RECORD call cannot make up"))
      << message;
  REPLAY {}
}

TEST(ReturnsFloatingPoint, FloatKeepsItsBits) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::Float);
  RECORD {
    EXPECT_RETURN(Ret::Float(), 0.1f);
    EXPECT_RETURN(Ret::Float(), -std::numeric_limits<float>::denorm_min());
  }
  REPLAY {
    EXPECT_EQ(Ret::Float(), 0.1f);
    float tiny = Ret::Float();
    EXPECT_TRUE(std::signbit(tiny));
    EXPECT_EQ(tiny, -std::numeric_limits<float>::denorm_min());
  }
}

TEST(ReturnsFloatingPoint, DoubleKeepsItsBits) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::Double);
  RECORD {
    EXPECT_RETURN(Ret::Double(), 1e300);
    EXPECT_RETURN(Ret::Double(), -0.0);
  }
  REPLAY {
    EXPECT_EQ(Ret::Double(), 1e300);
    EXPECT_TRUE(std::signbit(Ret::Double()));
  }
}

TEST(ReturnsFloatingPoint, LongDoubleKeepsX87Precision) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::LongDouble);
  const long double precise = 1.0L + LDBL_EPSILON;  // not representable as double
  RECORD {
    EXPECT_RETURN(Ret::LongDouble(), precise);
    EXPECT_RETURN(Ret::LongDouble(), precise);
  }
  REPLAY {
    EXPECT_TRUE(Ret::LongDouble() == precise);
    EXPECT_TRUE(RetCallers::LongDoubleTimesTwo() == precise * 2);
  }
}

TEST(ReturnsFloatingPoint, ManyLongDoubleReturnsKeepTheX87StackBalanced) {
  // Eight unbalanced x87 pushes would overflow the register stack (NaN).
  MockItNow::Mocker mocker;
  REGISTER(Ret::LongDouble).DefaultReturn(0.5L);
  RECORD {}
  REPLAY {
    long double sum = 0;
    for (int i = 0; i < 20; ++i) sum += RetCallers::LongDoubleTimesTwo();
    EXPECT_TRUE(sum == 20.0L);
  }
}

TEST(ReturnsFloatingPoint, FloatDoubleAndLongDoubleThroughACaller) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::Float);
  REGISTER(Ret::Double);
  REGISTER(Ret::LongDouble);
  RECORD {
    EXPECT_RETURN(Ret::Float(), 0.25f);
    EXPECT_RETURN(Ret::Double(), 0.5);
    EXPECT_RETURN(Ret::LongDouble(), 0.125L);
  }
  REPLAY { EXPECT_EQ(RetCallers::FloatingSum(), 0.875); }
}

TEST(ReturnsFloatingPoint, DefaultReturnConvertsAnInt) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::Double).DefaultReturn(2);
  RECORD {}
  REPLAY { EXPECT_EQ(Ret::Double(), 2.0); }
}

TEST(ReturnsStructs, SmallStructsInRegisters) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::SmallPair);
  REGISTER(Ret::SmallTwoLongs);
  REGISTER(Ret::SmallMixed);
  REGISTER(Ret::SmallVec2);
  RECORD {
    EXPECT_RETURN(Ret::SmallPair(), Pair{-1, 1 << 30});
    EXPECT_RETURN(Ret::SmallTwoLongs(), TwoLongs{1L << 30, -(1L << 29)});
    EXPECT_RETURN(Ret::SmallMixed(), Mixed{0.75, -9});
    EXPECT_RETURN(Ret::SmallVec2(), Vec2{1e10, -1e-10});
  }
  REPLAY {
    EXPECT_EQ(Ret::SmallPair(), (Pair{-1, 1 << 30}));
    EXPECT_EQ(Ret::SmallTwoLongs(), (TwoLongs{1L << 30, -(1L << 29)}));
    EXPECT_EQ(Ret::SmallMixed(), (Mixed{0.75, -9}));
    EXPECT_EQ(Ret::SmallVec2(), (Vec2{1e10, -1e-10}));
  }
}

TEST(ReturnsStructs, SmallStructsThroughACaller) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::SmallPair);
  REGISTER(Ret::SmallTwoLongs);
  REGISTER(Ret::SmallMixed);
  REGISTER(Ret::SmallVec2);
  RECORD {
    EXPECT_RETURN(Ret::SmallPair(), Pair{10, 20});
    EXPECT_RETURN(Ret::SmallTwoLongs(), TwoLongs{300, 400});
    EXPECT_RETURN(Ret::SmallMixed(), Mixed{5000.0, 6000});
    EXPECT_RETURN(Ret::SmallVec2(), Vec2{70000.0, 800000.0});
  }
  REPLAY { EXPECT_EQ(RetCallers::SmallSum(), 881730); }
}

TEST(ReturnsStructs, LargeStructThroughSret) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::BigStruct);
  const Large big{{10, 20, 30, 40, 50}};
  RECORD {
    EXPECT_RETURN(Ret::BigStruct(), big);
    EXPECT_RETURN(Ret::BigStruct(), big);
  }
  REPLAY {
    EXPECT_EQ(Ret::BigStruct(), big);
    EXPECT_EQ(RetCallers::LargeSum(), 150);
  }
}

TEST(ReturnsStructs, LargeStructFromInvoke) {
  MockItNow::Mocker mocker;
  int n = 0;
  mocker.Expect(&Ret::BigStruct, "Ret::BigStruct")
      .Invoke([&n] {
        ++n;
        return Large{{n, n, n, n, n}};
      })
      .Times(2);
  EXPECT_EQ(RetCallers::LargeSum(), 5);
  EXPECT_EQ(RetCallers::LargeSum(), 10);
}

TEST(ReturnsMoveOnly, UniquePtrIsHandedOver) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::MoveOnly);
  RECORD {
    EXPECT_RETURN(Ret::MoveOnly(), std::make_unique<int>(42));
    EXPECT_RETURN(Ret::MoveOnly(), std::make_unique<int>(43));
  }
  REPLAY {
    std::unique_ptr<int> p = Ret::MoveOnly();
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(*p, 42);
    EXPECT_EQ(RetCallers::MoveOnlyValue(), 43);
  }
}

TEST(ReturnsMoveOnly, BareRecordedCallReturnsNull) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::MoveOnly);
  RECORD { Ret::MoveOnly(); }
  REPLAY { EXPECT_EQ(RetCallers::MoveOnlyValue(), -1); }
}

TEST(ReturnsMoveOnly, ReturningTheSameValueTwiceIsAClearError) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Ret::MoveOnly);
    RECORD { EXPECT_RETURN(Ret::MoveOnly(), std::make_unique<int>(1)).Times(2); }
    REPLAY {
      EXPECT_EQ(RetCallers::MoveOnlyValue(), 1);
      EXPECT_THROW(RetCallers::MoveOnlyValue(), MockItNow::UnexpectedCallError);
    }
  }
  ASSERT_EQ(c.failures.size(), 1u) << c.All();
  EXPECT_TRUE(Contains(c.failures[0].message, "was already returned once")) << c.All();
}

TEST(ReturnsMoveOnly, InvokeMakesAFreshValueEachCall) {
  MockItNow::Mocker mocker;
  mocker.Expect(&Ret::MoveOnly, "Ret::MoveOnly")
      .Invoke([] { return std::make_unique<int>(7); })
      .Times(3);
  EXPECT_EQ(RetCallers::MoveOnlyValue() + RetCallers::MoveOnlyValue() +
                RetCallers::MoveOnlyValue(),
            21);
}

TEST(ReturnsString, ShortAndHeapAllocated) {
  MockItNow::Mocker mocker;
  REGISTER(Ret::String);
  const std::string longer(64, 'z');
  RECORD {
    EXPECT_RETURN(Ret::String(), std::string("ab"));
    EXPECT_RETURN(Ret::String(), longer);
    EXPECT_RETURN(Ret::String(), "c");  // a const char* converts
  }
  REPLAY {
    EXPECT_EQ(Ret::String(), "ab");
    EXPECT_EQ(RetCallers::StringTwice(), longer + "c");
  }
}
