// Member functions: static, non-virtual (const and non-const), virtual
// (through an object, or by name via the exported vtable), overloads and
// template instantiations.
#include <string>

#include "cut/members.h"
#include "test_support.h"

using mockitnow_test::CollectFailures;
using mockitnow_test::UsageMessage;
using mockitnow_test::Contains;
using Kind = MockItNow::Failure::Kind;


// ---- static members ----------------------------------------------------------

TEST(MembersStatic, IsMockedLikeAFreeFunction) {
  MockItNow::Mocker mocker;
  REGISTER(Config::Port);
  RECORD { EXPECT_RETURN(Config::Port("http"), 8080); }
  REPLAY { EXPECT_EQ(MemberCallers::HttpPortPlus(1), 8081); }
}

TEST(MembersStatic, ArgumentsAreMatched) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Config::Port);
    RECORD { EXPECT_RETURN(Config::Port("https"), 443); }
    REPLAY { MemberCallers::HttpPortPlus(0); }
  }
  EXPECT_TRUE(c.Has(Kind::kWrongArguments)) << c.All();
  EXPECT_TRUE(c.Has(Kind::kMissingCall)) << c.All();
}

// ---- non-virtual members -------------------------------------------------------

TEST(MembersNonVirtual, NonConstMemberIsMockedAndTheObjectUntouched) {
  MockItNow::Mocker mocker;
  REGISTER(Counter::Add);
  Counter counter(10);
  RECORD {
    EXPECT_RETURN(counter.Add(5), 100);
    EXPECT_RETURN(counter.Add(5), 200);
  }
  REPLAY { EXPECT_EQ(MemberCallers::AddTwice(counter, 5), 200); }
  EXPECT_EQ(counter.value(), 10);
}

TEST(MembersNonVirtual, ConstMemberIsMocked) {
  MockItNow::Mocker mocker;
  REGISTER(Counter::Get);
  const Counter counter(3);
  RECORD { EXPECT_RETURN(counter.Get(), -7); }
  REPLAY { EXPECT_EQ(MemberCallers::GetPlusOne(counter), -6); }
}

TEST(MembersNonVirtual, CallThroughChangesTheRealObject) {
  MockItNow::Mocker mocker;
  REGISTER(Counter::Add);
  Counter counter(1);
  RECORD {
    EXPECT_CALL_THROUGH(counter.Add(2));
    EXPECT_CALL_THROUGH(counter.Add(2));
  }
  REPLAY { EXPECT_EQ(MemberCallers::AddTwice(counter, 2), 5); }
  EXPECT_EQ(counter.value(), 5);
}

TEST(MembersNonVirtual, VoidMemberIsNotExecuted) {
  MockItNow::Mocker mocker;
  REGISTER(Counter::Reset);
  Counter counter(9);
  RECORD { counter.Reset(); }
  REPLAY { counter.Reset(); }
  EXPECT_EQ(counter.value(), 9);
}

TEST(MembersNonVirtual, InvokeSeesTheObject) {
  MockItNow::Mocker mocker;
  Counter a(100), b(200);
  mocker.Expect(&Counter::Get, "Counter::Get")
      .Invoke([](const Counter* self) { return self->value() * 2; })
      .Times(2);
  EXPECT_EQ(MemberCallers::GetPlusOne(a), 201);
  EXPECT_EQ(MemberCallers::GetPlusOne(b), 401);
}

TEST(MembersNonVirtual, OnObjectSelectsTheReceiver) {
  MockItNow::Mocker mocker;
  Counter a(1), b(2);
  mocker.Expect(&Counter::Get, "Counter::Get").OnObject(&a).Return(10);
  mocker.Expect(&Counter::Get, "Counter::Get").OnObject(&b).Return(20);
  EXPECT_EQ(MemberCallers::GetPlusOne(b), 21);
  EXPECT_EQ(MemberCallers::GetPlusOne(a), 11);
}

TEST(MembersNonVirtual, PointerToABaseMemberThroughADerivedClassIsRefused) {
  MockItNow::Mocker mocker;
  int (Both::*through_derived)() const = &BaseB::GetB;  // adjusts `this` by sizeof(BaseA)
  std::string msg = UsageMessage([&] { mocker.Register(through_derived, "Both::GetB"); });
  EXPECT_TRUE(Contains(msg, "adjusts `this`")) << msg;
  // Through the declaring class it works.
  REGISTER(BaseB::GetB).DefaultReturn(40);
  RECORD {}
  REPLAY { EXPECT_EQ(MemberCallers::SumAB(Both{}), 41); }
}

// ---- virtual members -----------------------------------------------------------

TEST(MembersVirtual, RegisterVirtualMocksTheObjectsImplementation) {
  MockItNow::Mocker mocker;
  Square sq(2);
  Circle ci(1);
  REGISTER_VIRTUAL(sq, Square::Area);
  RECORD { EXPECT_RETURN(sq.Area(), 100.5); }
  // Circle::Area is other code: it runs for real.
  REPLAY { EXPECT_DOUBLE_EQ(MemberCallers::TotalArea(sq, ci), 103.5); }
}

TEST(MembersVirtual, RegisterVirtualThroughABaseReferenceUsesTheDynamicType) {
  MockItNow::Mocker mocker;
  Square sq(3);
  const Shape& shape = sq;
  REGISTER_VIRTUAL(shape, Shape::Name);  // Square::Name, the override
  RECORD { EXPECT_RETURN(shape.Name(), std::string("mocked")); }
  REPLAY { EXPECT_EQ(MemberCallers::Describe(sq), "mocked/9"); }
}

TEST(MembersVirtual, RegisteringOneImplementationLeavesTheInheritedOneReal) {
  MockItNow::Mocker mocker;
  Square sq(1);
  Circle ci(2);  // uses Shape::Name
  REGISTER_VIRTUAL(sq, Square::Name).DefaultReturn(std::string("sq!"));
  RECORD {}
  REPLAY {
    EXPECT_EQ(MemberCallers::Describe(sq), "sq!/1");
    EXPECT_EQ(MemberCallers::Describe(ci), "shape/12");
  }
}

TEST(MembersVirtual, InheritedImplementationIsMockedForEveryClassUsingIt) {
  MockItNow::Mocker mocker;
  Circle ci(1);
  REGISTER_VIRTUAL(ci, Shape::Name).DefaultReturn(std::string("base"));  // Shape::Name
  Square sq(1);
  RECORD {}
  REPLAY {
    EXPECT_EQ(MemberCallers::Describe(ci), "base/3");
    EXPECT_EQ(MemberCallers::Describe(sq), "square/1");  // overrides it
  }
}

TEST(MembersVirtual, RegisterByNameFindsTheExportedVtable) {
  // REGISTER(Square::Area) resolves the vtable _ZTV6Square with dlsym; this
  // executable is linked with ENABLE_EXPORTS so it is visible.
  MockItNow::Mocker mocker;
  REGISTER(Square::Area);
  Square sq(5);
  RECORD { EXPECT_RETURN(sq.Area(), 1.25); }
  REPLAY { EXPECT_DOUBLE_EQ(MemberCallers::TotalArea(sq, Circle(0)), 1.25); }
}

TEST(MembersVirtual, RegisterByNameAndRegisterVirtualAreTheSameRegistration) {
  CollectFailures c;
  {
    MockItNow::Mocker mocker;
    Square sq(1);
    REGISTER(Square::Area);
    REGISTER_VIRTUAL(sq, Square::Area);
  }
  ASSERT_EQ(c.failures.size(), 1u) << c.All();
  EXPECT_TRUE(Contains(c.failures[0].message, "is registered twice")) << c.All();
}

TEST(MembersVirtual, RegisterByNameOfAHiddenVtableIsAClearError) {
  MockItNow::Mocker mocker;
#ifdef _WIN32
  // A PE image's COFF symbol table has no hidden visibility: the vtable is
  // found there, and registering by name simply works.
  REGISTER(Hidden::Value).DefaultReturn(6);
  RECORD {}
  Hidden named;
  REPLAY { EXPECT_EQ(MemberCallers::HiddenValue(named), 6); }
  return;
#endif
  std::string msg = UsageMessage([] { REGISTER(Hidden::Value); });
  EXPECT_TRUE(Contains(msg, "cannot register Hidden::Value")) << msg;
  EXPECT_TRUE(Contains(msg, "vtable of Hidden is not visible in the symbol tables")) << msg;
  EXPECT_TRUE(Contains(msg, "REGISTER_VIRTUAL(object, Class::Method)")) << msg;
  // The documented alternative works.
  Hidden h;
  REGISTER_VIRTUAL(h, Hidden::Value).DefaultReturn(6);
  RECORD {}
  REPLAY { EXPECT_EQ(MemberCallers::HiddenValue(h), 6); }
}

TEST(MembersVirtual, RegisterByNameOfAPureVirtualIsAClearError) {
  // Shape's vtable slot for Area() is __cxa_pure_virtual: not instrumented.
  MockItNow::Mocker mocker;
  std::string msg = UsageMessage([] { REGISTER(Shape::Area); });
#if defined(_WIN32) && !defined(__clang__)
  // A static mingw-w64 gcc link leaves the slot empty (__cxa_pure_virtual
  // is weak there); with clang it is libstdc++'s, as on Linux.
  EXPECT_TRUE(Contains(msg, "cannot register Shape::Area")) << msg;
  EXPECT_TRUE(Contains(msg, "it is a pure virtual function")) << msg;
#else
  EXPECT_TRUE(Contains(msg, "cannot mock Shape::Area() const")) << msg;
  EXPECT_TRUE(Contains(msg, "has no hook call")) << msg;
#endif
}

// ---- overloads -----------------------------------------------------------------

TEST(MembersOverloads, EachFreeOverloadIsItsOwnFunction) {
  MockItNow::Mocker mocker;
  REGISTER_OVERLOAD(int(int), Parse::Value).DefaultReturn(1000);
  REGISTER_OVERLOAD(int(const std::string&), Parse::Value);
  RECORD { EXPECT_RETURN(Parse::Value(std::string("abc")), 20000); }
  // Value(double) is not registered: 0.5 * 10 = 5.
  REPLAY { EXPECT_EQ(MemberCallers::ParseAll(), 21005); }
}

TEST(MembersOverloads, ConstAndNonConstMemberOverloads) {
  MockItNow::Mocker mocker;
  REGISTER_OVERLOAD(std::string(int) const, Printer::Print);
  REGISTER_OVERLOAD(std::string(int), Printer::Print);
  Printer p;
  const Printer& cp = p;
  RECORD {
    EXPECT_RETURN(cp.Print(1), std::string("C1"));
    EXPECT_RETURN(p.Print(2), std::string("M2"));
  }
  REPLAY {
    EXPECT_EQ(MemberCallers::PrintBoth(p), "C1,str:x");
    EXPECT_EQ(MemberCallers::PrintMutable(p), "M2");
  }
}

// ---- templates -----------------------------------------------------------------

TEST(MembersTemplates, FunctionTemplateInstantiationsAreSeparate) {
  MockItNow::Mocker mocker;
  REGISTER(Largest<int>);
  RECORD { EXPECT_RETURN(Largest(3, 4), -1); }
  REPLAY {
    EXPECT_EQ(MemberCallers::LargestInt(3, 4), -1);
    EXPECT_DOUBLE_EQ(MemberCallers::LargestDouble(3.5, 4.5), 4.5);  // <double> is real
  }
}

TEST(MembersTemplates, DoubleInstantiation) {
  MockItNow::Mocker mocker;
  REGISTER(Largest<double>);
  RECORD { EXPECT_RETURN(Largest(1.0, 2.0), 0.25); }
  REPLAY { EXPECT_DOUBLE_EQ(MemberCallers::LargestDouble(1.0, 2.0), 0.25); }
}

TEST(MembersTemplates, ClassTemplateMembers) {
  MockItNow::Mocker mocker;
  REGISTER(Box<int>::Set);
  REGISTER(Box<int>::Get);
  Box<int> box(1);
  RECORD {
    box.Set(5);
    EXPECT_RETURN(box.Get(), 77);
  }
  REPLAY { EXPECT_EQ(MemberCallers::BoxRoundTrip(box, 5), 77); }
}

TEST(MembersTemplates, ClassTemplateOfStdStringMember) {
  MockItNow::Mocker mocker;
  REGISTER(Box<std::string>::Get);
  Box<std::string> box("real");
  RECORD { EXPECT_RETURN(box.Get(), std::string("fake")); }
  REPLAY { EXPECT_EQ(MemberCallers::BoxString(box), "fake"); }
}

TEST(MembersTemplates, HeaderTemplateWhoseUninstrumentedCopyWinsIsRefused) {
  // Smallest<int> is defined in the header; this (uninstrumented) test TU
  // emits a copy and comes first on the link line, so the linker keeps it.
  // Registration must say the code has no hook instead of mocking nothing.
  MockItNow::Mocker mocker;
  std::string msg = UsageMessage([] { REGISTER(Smallest<int>); });
  EXPECT_TRUE(Contains(msg, "has no hook call")) << msg;
  EXPECT_EQ(MemberCallers::SmallestInt(4, 2), 2);
}
