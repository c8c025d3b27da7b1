// Opaque handles: a C library whose struct is defined only in its .c file
// (cut/opaque.h is all this test sees). Every verb must work on pointers,
// const pointers, pointer-to-pointer out-parameters, returned pointers and
// references to the incomplete type, called from C and from C++.
#include "cut/opaque.h"
#include "test_support.h"

using mockitnow_test::CollectFailures;
using mockitnow_test::Contains;
using Kind = MockItNow::Failure::Kind;

namespace {
// Addresses that stand for handles the library never made: the mocks must
// pass them through untouched and the real library must never see them.
int fake_storage[2];
OpqHandle* const kFake = reinterpret_cast<OpqHandle*>(&fake_storage[0]);
OpqHandle* const kOther = reinterpret_cast<OpqHandle*>(&fake_storage[1]);

// A real handle, closed at the end of the test.
struct Real {
  explicit Real(int id) : h(opq_open(id)) {}
  ~Real() { opq_close(h); }
  OpqHandle* h;
};
}  // namespace

TEST(Opaque, RecordReplayMatchesTheHandleByAddress) {
  Real r(6);
  MockItNow::Mocker mocker;
  REGISTER(opq_use);
  RECORD {
    EXPECT_RETURN(opq_use(r.h, 3), 42);
    EXPECT_RETURN(opq_use(kFake, 4), 43);
  }
  REPLAY {
    EXPECT_EQ(opq_c_use(r.h, 3), 42);   // from C
    EXPECT_EQ(OpqCpp::Use(kFake, 4), 43);  // from C++
  }
}

TEST(Opaque, AnotherHandleIsAMismatchThatNamesTheType) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(opq_use);
    RECORD { EXPECT_RETURN(opq_use(kFake, 1), 1); }
    REPLAY { opq_c_use(kOther, 1); }
  }
  ASSERT_TRUE(c.Has(Kind::kWrongArguments)) << c.All();
  EXPECT_TRUE(Contains(c.failures[0].message, "(OpqHandle*)")) << c.All();
  EXPECT_EQ(MockItNow::internal::PrintValue(static_cast<const OpqHandle*>(nullptr)),
            "NULL (OpqHandle const*)");
}

TEST(Opaque, ConstHandleAndReturnedHandle) {
  MockItNow::Mocker mocker;
  REGISTER(opq_open);
  REGISTER(opq_use);
  REGISTER(opq_close);
  REGISTER(opq_id);
  RECORD {
    EXPECT_RETURN(opq_open(5), kFake);
    EXPECT_RETURN(opq_use(kFake, 2), 99);
    opq_close(kFake);
    EXPECT_RETURN(opq_id(kOther), 7);
  }
  REPLAY {
    EXPECT_EQ(opq_c_open_use(5, 2), 99);
    EXPECT_EQ(OpqCpp::IdOf(kOther), 7);
  }
}

TEST(Opaque, DefaultReturnOfAHandle) {
  MockItNow::Mocker mocker;
  REGISTER(opq_open).DefaultReturn(kFake);
  REGISTER(opq_use).DefaultReturn(8);
  auto close = REGISTER(opq_close).DefaultInvoke([](OpqHandle*) {});  // not freed
  EXPECT_EQ(opq_c_open_use(1, 1), 8);
  EXPECT_EQ(opq_c_open_use(2, 1), 8);
  EXPECT_EQ(close.CallCount(), 2u);
}

TEST(Opaque, SpyKeepsTheHandleAndCallsTheLibrary) {
  Real r(7);
  MockItNow::Mocker mocker;
  auto spy = SPY(opq_use);
  EXPECT_EQ(opq_c_use(r.h, 3), 21);
  EXPECT_EQ(OpqCpp::Use(r.h, 2), 14);
  ASSERT_EQ(spy.CallCount(), 2u);
  EXPECT_EQ(spy.Arg<0>(0), r.h);
  EXPECT_EQ(spy.Arg<1>(1), 2);
}

TEST(Opaque, ExpectCallWithReturnAndPredicate) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(opq_use).With(kFake, 3).Return(5);
  MOCKITNOW_EXPECT_CALL(opq_id)
      .With(MockItNow::Matches([](const OpqHandle* h) { return h == kOther; }, "kOther"))
      .Return(6);
  EXPECT_EQ(opq_c_use(kFake, 3), 5);
  EXPECT_EQ(OpqCpp::IdOf(kOther), 6);
}

TEST(Opaque, SetArgWritesAHandleThroughAPointerToPointer) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(opq_create).With(4, MockItNow::Any).SetArg<1>(kFake).Return(0);
  MOCKITNOW_EXPECT_CALL(opq_id).With(kFake).Return(44);
  MOCKITNOW_EXPECT_CALL(opq_close).With(kFake);
  EXPECT_EQ(opq_c_create_id(4), 44);
}

TEST(Opaque, OutWritesAHandleThroughAPointerToPointer) {
  MockItNow::Mocker mocker;
  REGISTER(opq_create);
  REGISTER(opq_id);
  REGISTER(opq_close);
  RECORD {
    EXPECT_RETURN(opq_create(4, MockItNow::Out(kFake)), 0);
    EXPECT_RETURN(opq_id(kFake), 44);
    opq_close(kFake);
    EXPECT_RETURN(opq_create(9, nullptr), 0).SetOut(1, kOther);
  }
  REPLAY {
    EXPECT_EQ(opq_c_create_id(4), 44);
    EXPECT_EQ(OpqCpp::Create(9), kOther);
  }
}

TEST(Opaque, SetOutOfAValueThroughTheHandleIsRefusedInWords) {
  CollectFailures c;
  MockItNow::Mocker mocker;
  REGISTER(opq_use);
  RECORD { EXPECT_RETURN(opq_use(kFake, 1), 0).SetOut(0, 5); }
  REPLAY { opq_c_use(kFake, 1); }
  EXPECT_TRUE(c.Has(Kind::kUsage)) << c.All();
  EXPECT_TRUE(Contains(c.All(), "points to OpqHandle, an incomplete type")) << c.All();
}

TEST(Opaque, ReferenceToTheIncompleteType) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(OpqCpp::IdRef).With(MockItNow::Any).Return(3);
  EXPECT_EQ(OpqCpp::IdRef(*kFake), 3);  // never read: only its address exists
}

TEST(Opaque, ReturnsAReferenceToTheIncompleteType) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(OpqCpp::Deref).With(kOther).Return(*kFake);
  EXPECT_EQ(&OpqCpp::Deref(kOther), kFake);
}

TEST(Opaque, AnArrayOfHandlesIsSeenThroughItsFirstElement) {
  Real a(2), b(3);
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL(opq_sum)
      .With(MockItNow::Matches([&](OpqHandle* const* hs) { return hs[0] == a.h && hs[1] == b.h; },
                               "{a, b}"),
            2)
      .Return(-5);
  EXPECT_EQ(opq_c_sum2(a.h, b.h), -5);
}

TEST(Opaque, SpyOfAnArrayOfHandlesRunsTheLibrary) {
  Real a(2), b(3);
  MockItNow::Mocker mocker;
  auto spy = SPY(opq_sum);
  EXPECT_EQ(opq_c_sum2(a.h, b.h), 5);
  ASSERT_EQ(spy.CallCount(), 1u);
  EXPECT_EQ(spy.Arg<1>(0), 2);
}

TEST(Opaque, ReferenceArgumentsPrintTheirAddressAndType) {
  EXPECT_TRUE(Contains(MockItNow::internal::PrintValue(*kFake), "OpqHandle at 0x"))
      << MockItNow::internal::PrintValue(*kFake);
}
