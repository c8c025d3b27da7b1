// The compile-time API suite: every public verb on every kind of parameter
// and return type a real API declares (cut/api_suite.h). Each TEST is one
// kind; its four blocks are REGISTER with a default, SPY, the direct
// MOCKITNOW_EXPECT_CALL and RECORD/REPLAY, each instantiated and run once.
// The refusals (variadic functions, lambdas, data members, unconvertible
// return values) are compile-fail tests: compile_fail.* in CMakeLists.txt.
#include <string>
#include <utility>

#include "cut/api_suite.h"
#include "test_support.h"

namespace {
int storage[4];
// Addresses that stand for handles the library never made.
Api::Handle* const kFake = reinterpret_cast<Api::Handle*>(&storage[0]);
Api::Handle* const kOther = reinterpret_cast<Api::Handle*>(&storage[1]);
int Identity(int x) { return x; }
int Negate(int x) { return -x; }
}  // namespace

TEST(ApiSuite, Value) {
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::Value).DefaultReturn(-7);
    EXPECT_EQ(Api::Value(1), -7);
  }
  {
    MockItNow::Mocker mocker;
    auto spy = SPY(Api::Value);
    EXPECT_EQ(Api::Value(4), 5);
    ASSERT_EQ(spy.CallCount(), 1u);
    EXPECT_EQ(spy.Arg<0>(0), 4);
  }
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Api::Value).With(3).Return(30);
    EXPECT_EQ(Api::Value(3), 30);
  }
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::Value);
    RECORD { EXPECT_RETURN(Api::Value(2), 20); }
    REPLAY { EXPECT_EQ(Api::Value(2), 20); }
  }
}

TEST(ApiSuite, Pointer) {
  int a[3] = {};
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::Pointer).DefaultReturn(&a[2]);
    EXPECT_EQ(Api::Pointer(&a[0]), &a[2]);
  }
  {
    MockItNow::Mocker mocker;
    auto spy = SPY(Api::Pointer);
    EXPECT_EQ(Api::Pointer(&a[0]), &a[1]);
    EXPECT_EQ(spy.Arg<0>(0), &a[0]);
  }
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Api::Pointer).With(&a[1]).Return(nullptr);
    EXPECT_EQ(Api::Pointer(&a[1]), nullptr);
  }
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::Pointer);
    RECORD { EXPECT_RETURN(Api::Pointer(&a[1]), &a[0]); }
    REPLAY { EXPECT_EQ(Api::Pointer(&a[1]), &a[0]); }
  }
}

TEST(ApiSuite, Reference) {
  int x = 1, y = 2;
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::Reference).DefaultReturn(y);
    EXPECT_EQ(&Api::Reference(x), &y);
  }
  {
    MockItNow::Mocker mocker;
    auto spy = SPY(Api::Reference);
    EXPECT_EQ(&Api::Reference(x), &x);
    EXPECT_EQ(spy.Arg<0>(0), 1);
  }
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Api::Reference).With(1).Return(y);
    EXPECT_EQ(&Api::Reference(x), &y);
  }
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::Reference);
    RECORD { EXPECT_RETURN(Api::Reference(x), y); }
    REPLAY { EXPECT_EQ(&Api::Reference(x), &y); }
  }
}

TEST(ApiSuite, RvalueReference) {
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::Rvalue).DefaultReturn(std::size_t{99});
    EXPECT_EQ(Api::Rvalue(std::string("abc")), 99u);
  }
  {
    MockItNow::Mocker mocker;
    auto spy = SPY(Api::Rvalue);
    EXPECT_EQ(Api::Rvalue(std::string("abcd")), 4u);
    EXPECT_EQ(spy.Arg<0>(0), "abcd");  // kept before the body moved from it
  }
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Api::Rvalue).With(std::string("ab")).Return(std::size_t{5});
    EXPECT_EQ(Api::Rvalue(std::string("ab")), 5u);
  }
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::Rvalue);
    RECORD { EXPECT_RETURN(Api::Rvalue(std::string("xy")), std::size_t{7}); }
    REPLAY { EXPECT_EQ(Api::Rvalue(std::string("xy")), 7u); }
  }
}

TEST(ApiSuite, OpaquePointer) {
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::Opaque).DefaultReturn(kOther);
    EXPECT_EQ(Api::Opaque(kFake), kOther);
  }
  {
    MockItNow::Mocker mocker;
    auto spy = SPY(Api::Opaque);
    EXPECT_EQ(Api::Opaque(kFake), kFake);
    EXPECT_EQ(spy.Arg<0>(0), kFake);
  }
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Api::Opaque).With(kFake).Return(nullptr);
    EXPECT_EQ(Api::Opaque(kFake), nullptr);
  }
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::Opaque);
    RECORD { EXPECT_RETURN(Api::Opaque(kOther), kFake); }
    REPLAY { EXPECT_EQ(Api::Opaque(kOther), kFake); }
  }
}

TEST(ApiSuite, PointerToPointer) {
  Api::Handle* got = nullptr;
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::PointerToPointer).DefaultReturn(-1);
    EXPECT_EQ(Api::PointerToPointer(1, &got), -1);
    EXPECT_EQ(got, nullptr);
  }
  {
    MockItNow::Mocker mocker;
    auto spy = SPY(Api::PointerToPointer);
    EXPECT_EQ(Api::PointerToPointer(8, &got), 0);
    EXPECT_EQ(Api::HandleId(got), 8);
    EXPECT_EQ(spy.Arg<1>(0), &got);
    Api::FreeHandle(got);
    got = nullptr;
  }
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Api::PointerToPointer).With(2, MockItNow::Any).SetArg<1>(kFake)
        .Return(0);
    EXPECT_EQ(Api::PointerToPointer(2, &got), 0);
    EXPECT_EQ(got, kFake);
  }
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::PointerToPointer);
    RECORD { EXPECT_RETURN(Api::PointerToPointer(3, MockItNow::Out(kOther)), 0); }
    REPLAY { EXPECT_EQ(Api::PointerToPointer(3, &got), 0); }
    EXPECT_EQ(got, kOther);
  }
}

TEST(ApiSuite, FunctionPointer) {
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::FunctionPointer).DefaultReturn(&Negate);
    EXPECT_EQ(Api::FunctionPointer(&Identity)(3), -3);
  }
  {
    MockItNow::Mocker mocker;
    auto spy = SPY(Api::FunctionPointer);
    EXPECT_EQ(Api::FunctionPointer(&Identity), &Identity);
    EXPECT_EQ(spy.Arg<0>(0), &Identity);
  }
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Api::FunctionPointer).With(&Identity).Return(&Negate);
    EXPECT_EQ(Api::FunctionPointer(&Identity), &Negate);
  }
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::FunctionPointer);
    RECORD { EXPECT_RETURN(Api::FunctionPointer(&Negate), &Identity); }
    REPLAY { EXPECT_EQ(Api::FunctionPointer(&Negate), &Identity); }
  }
}

TEST(ApiSuite, MemberPointer) {
  const Api::Record r{4, 9};
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::MemberPointer).DefaultReturn(-1);
    EXPECT_EQ(Api::MemberPointer(&Api::Record::id, r), -1);
  }
  {
    MockItNow::Mocker mocker;
    auto spy = SPY(Api::MemberPointer);
    EXPECT_EQ(Api::MemberPointer(&Api::Record::size, r), 9);
    EXPECT_TRUE(spy.Arg<0>(0) == &Api::Record::size);
  }
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Api::MemberPointer).With(&Api::Record::id, MockItNow::Any)
        .Return(40);
    EXPECT_EQ(Api::MemberPointer(&Api::Record::id, r), 40);
  }
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::MemberPointer);
    RECORD { EXPECT_RETURN(Api::MemberPointer(&Api::Record::size, r), 90).IgnoreArg(1); }
    REPLAY { EXPECT_EQ(Api::MemberPointer(&Api::Record::size, r), 90); }
  }
}

TEST(ApiSuite, StdFunction) {
  const std::function<int(int)> twice = [](int x) { return 2 * x; };
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::StdFunction).DefaultReturn(-5);
    EXPECT_EQ(Api::StdFunction(twice, 1), -5);
  }
  {
    MockItNow::Mocker mocker;
    auto spy = SPY(Api::StdFunction);
    EXPECT_EQ(Api::StdFunction(twice, 3), 6);
    EXPECT_EQ(spy.Arg<0>(0)(5), 10);  // the spy keeps a copy of the function
    EXPECT_EQ(spy.Arg<1>(0), 3);
  }
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Api::StdFunction)
        .With(MockItNow::Matches([](const std::function<int(int)>& f) { return f(1) == 2; }),
              4)
        .Return(44);
    EXPECT_EQ(Api::StdFunction(twice, 4), 44);
  }
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::StdFunction);
    RECORD { EXPECT_RETURN(Api::StdFunction(twice, 2), 22).IgnoreArg(0); }
    REPLAY { EXPECT_EQ(Api::StdFunction(twice, 2), 22); }
  }
}

TEST(ApiSuite, StringView) {
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::StringView).DefaultReturn(std::size_t{0});
    EXPECT_EQ(Api::StringView("abc"), 0u);
  }
  {
    MockItNow::Mocker mocker;
    auto spy = SPY(Api::StringView);
    EXPECT_EQ(Api::StringView("abcde"), 5u);
    EXPECT_EQ(spy.Arg<0>(0), "abcde");
  }
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Api::StringView).With(std::string_view("key")).Return(std::size_t{1});
    EXPECT_EQ(Api::StringView(std::string("key")), 1u);  // matched by content
  }
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::StringView);
    RECORD { EXPECT_RETURN(Api::StringView("k"), std::size_t{2}); }
    REPLAY { EXPECT_EQ(Api::StringView("k"), 2u); }
  }
}

TEST(ApiSuite, StringViewIsCopiedWhenRecorded) {
  MockItNow::Mocker mocker;
  REGISTER(Api::StringView);
  RECORD {
    std::string* key = new std::string("a rather long key, not in SSO");
    EXPECT_RETURN(Api::StringView(*key), std::size_t{3});
    delete key;  // the recorded view's characters are gone
  }
  REPLAY { EXPECT_EQ(Api::StringView("a rather long key, not in SSO"), 3u); }
}

TEST(ApiSuite, DecayedArray) {
  const int values[3] = {1, 2, 3};
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::Array).DefaultReturn(-6);
    EXPECT_EQ(Api::Array(values, 3), -6);
  }
  {
    MockItNow::Mocker mocker;
    auto spy = SPY(Api::Array);
    EXPECT_EQ(Api::Array(values, 3), 6);
    EXPECT_EQ(spy.Arg<0>(0), &values[0]);
  }
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Api::Array).With(values, 3).Return(60);
    EXPECT_EQ(Api::Array(values, 3), 60);
  }
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::Array);
    RECORD { EXPECT_RETURN(Api::Array(values, 2), 30); }
    REPLAY { EXPECT_EQ(Api::Array(values, 2), 30); }
  }
}

TEST(ApiSuite, Enum) {
  using Api::Color;
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::Enum).DefaultReturn(Color::kBlue);
    EXPECT_EQ(Api::Enum(Color::kRed), Color::kBlue);
  }
  {
    MockItNow::Mocker mocker;
    auto spy = SPY(Api::Enum);
    EXPECT_EQ(Api::Enum(Color::kGreen), Color::kGreen);
    EXPECT_EQ(spy.Arg<0>(0), Color::kGreen);
  }
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Api::Enum).With(Color::kRed).Return(Color::kGreen);
    EXPECT_EQ(Api::Enum(Color::kRed), Color::kGreen);
  }
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::Enum);
    RECORD { EXPECT_RETURN(Api::Enum(Color::kBlue), Color::kRed); }
    REPLAY { EXPECT_EQ(Api::Enum(Color::kBlue), Color::kRed); }
  }
}

TEST(ApiSuite, BitFieldStruct) {
  const Api::Flags in{2, 7};
  const Api::Flags out{5, 1};
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::BitField).DefaultReturn(out);
    EXPECT_TRUE(Api::BitField(in) == out);
  }
  {
    MockItNow::Mocker mocker;
    auto spy = SPY(Api::BitField);
    EXPECT_EQ(Api::BitField(in).level, 8u);
    EXPECT_TRUE(spy.Arg<0>(0) == in);
  }
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Api::BitField).With(in).Return(out);
    EXPECT_TRUE(Api::BitField(in) == out);
  }
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::BitField);
    RECORD { EXPECT_RETURN(Api::BitField(out), in); }
    REPLAY { EXPECT_TRUE(Api::BitField(out) == in); }
  }
}

TEST(ApiSuite, OverAlignedByValue) {
  const Api::Wide in{{1, 2, 3, 4}};
  const Api::Wide out{{9, 8, 7, 6}};
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::OverAligned).DefaultReturn(out);
    EXPECT_TRUE(Api::OverAligned(in) == out);
  }
  {
    MockItNow::Mocker mocker;
    auto spy = SPY(Api::OverAligned);
    EXPECT_EQ(Api::OverAligned(in).v[0], 2.0);
    EXPECT_TRUE(spy.Arg<0>(0) == in);
  }
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Api::OverAligned).With(in).Return(out);
    EXPECT_TRUE(Api::OverAligned(in) == out);
  }
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::OverAligned);
    RECORD { EXPECT_RETURN(Api::OverAligned(out), in); }
    REPLAY { EXPECT_TRUE(Api::OverAligned(out) == in); }
  }
}

TEST(ApiSuite, Nodiscard) {
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::Nodiscard).DefaultReturn(1);
    EXPECT_EQ(Api::Nodiscard(5), 1);
  }
  {
    MockItNow::Mocker mocker;
    auto spy = SPY(Api::Nodiscard);
    EXPECT_EQ(Api::Nodiscard(5), 15);
    EXPECT_EQ(spy.Arg<0>(0), 5);
  }
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Api::Nodiscard).With(2).Return(-2);
    EXPECT_EQ(Api::Nodiscard(2), -2);
  }
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::Nodiscard);
    RECORD { EXPECT_RETURN(Api::Nodiscard(3), 33); }
    REPLAY { EXPECT_EQ(Api::Nodiscard(3), 33); }
  }
}

TEST(ApiSuite, Noexcept) {
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::Noexcept).DefaultReturn(0);
    EXPECT_EQ(Api::Noexcept(5), 0);
  }
  {
    MockItNow::Mocker mocker;
    auto spy = SPY(Api::Noexcept);
    EXPECT_EQ(Api::Noexcept(5), 4);
    EXPECT_EQ(spy.Arg<0>(0), 5);
  }
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Api::Noexcept).With(2).Return(20);
    EXPECT_EQ(Api::Noexcept(2), 20);
  }
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::Noexcept);
    RECORD { EXPECT_RETURN(Api::Noexcept(3), 30); }
    REPLAY { EXPECT_EQ(Api::Noexcept(3), 30); }
  }
}

TEST(ApiSuite, VoidReturn) {
  const int before = Api::VoidTotal();
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::Void).DefaultInvoke([](int) {});
    Api::Void(100);
    EXPECT_EQ(Api::VoidTotal(), before);  // the body did not run
  }
  {
    MockItNow::Mocker mocker;
    auto spy = SPY(Api::Void);
    Api::Void(1);
    EXPECT_EQ(Api::VoidTotal(), before + 1);
    EXPECT_EQ(spy.Arg<0>(0), 1);
  }
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Api::Void).With(4);
    Api::Void(4);
    EXPECT_EQ(Api::VoidTotal(), before + 1);
  }
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::Void);
    RECORD { Api::Void(5); }
    REPLAY { Api::Void(5); }
    EXPECT_EQ(Api::VoidTotal(), before + 1);
  }
}

TEST(ApiSuite, ConstReferenceReturn) {
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::ConstRefReturn).DefaultReturn(std::string("mocked"));
    EXPECT_EQ(Api::ConstRefReturn(1), "mocked");
  }
  {
    MockItNow::Mocker mocker;
    auto spy = SPY(Api::ConstRefReturn);
    EXPECT_EQ(Api::ConstRefReturn(2), "two");
    EXPECT_EQ(spy.Arg<0>(0), 2);
  }
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Api::ConstRefReturn).With(0).Return(std::string("nil"));
    EXPECT_EQ(Api::ConstRefReturn(0), "nil");
  }
  {
    MockItNow::Mocker mocker;
    REGISTER(Api::ConstRefReturn);
    RECORD { EXPECT_RETURN(Api::ConstRefReturn(1), std::string("uno")); }
    REPLAY { EXPECT_EQ(Api::ConstRefReturn(1), "uno"); }
  }
}
