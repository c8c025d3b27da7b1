// Selecting what to register: one overload out of every kind of overload set
// (templates mixed in, const and non-const, ref-qualified, noexcept, static
// members, free functions, the standard library's), through REGISTER_OVERLOAD,
// SPY_OVERLOAD and MOCKITNOW_EXPECT_CALL_OVERLOAD; and a static function
// reachable only through a pointer. Each test also calls a sibling overload,
// which must still run for real.
#include <fstream>
#include <vector>

#include "cut/overloads.h"
#include "test_support.h"

TEST(Overloads, MemberSetWithATemplateNeedsTheClassInTheSignature) {
  MockItNow::Mocker mocker;
  REGISTER_OVERLOAD(int (Ovl::*)(int), Ovl::Mixed);
  RECORD { EXPECT_RETURN(Ovl().Mixed(1), -100); }
  REPLAY { EXPECT_EQ(OvlCallers::Mixed(1), -100); }
  EXPECT_EQ(Ovl().Mixed(1.5, 2), -2);  // the template: never registered
}

TEST(Overloads, FreeSetWithATemplate) {
  MockItNow::Mocker mocker;
  REGISTER_OVERLOAD(int(int), Pick);
  RECORD { EXPECT_RETURN(Pick(2), -1); }
  REPLAY {
    EXPECT_EQ(OvlCallers::Pick(2), -1);
    EXPECT_EQ(OvlCallers::PickD(), 71);
  }
}

TEST(Overloads, StaticMemberSetWithATemplate) {
  MockItNow::Mocker mocker;
  REGISTER_OVERLOAD(int(int), Ovl::Stat);
  RECORD { EXPECT_RETURN(Ovl::Stat(3), -3); }
  REPLAY {
    EXPECT_EQ(OvlCallers::Stat(3), -3);
    EXPECT_EQ(OvlCallers::StatD(), 61);
  }
}

TEST(Overloads, StaticAndNonStaticInOneSet) {
  {
    MockItNow::Mocker mocker;
    REGISTER_OVERLOAD(int(int), Ovl::Both);  // the static one
    RECORD { EXPECT_RETURN(Ovl::Both(1), -1); }
    REPLAY {
      EXPECT_EQ(OvlCallers::BothStatic(1), -1);
      EXPECT_EQ(OvlCallers::BothMember(), 91);  // the member is not mocked
    }
  }
  {
    MockItNow::Mocker mocker;
    auto spy = SPY_OVERLOAD(int(double) const, Ovl::Both);  // the member
    EXPECT_EQ(OvlCallers::BothMember(), 91);
    EXPECT_EQ(OvlCallers::BothStatic(2), 92);
    ASSERT_EQ(spy.CallCount(), 1u);
    EXPECT_EQ(spy.Arg<0>(0), 0.5);
  }
}

TEST(Overloads, ConstAndNonConst) {
  MockItNow::Mocker mocker;
  REGISTER_OVERLOAD(int(int) const, Ovl::Cv);
  RECORD {
    const Ovl o{};
    EXPECT_RETURN(o.Cv(4), -4);
  }
  REPLAY {
    EXPECT_EQ(OvlCallers::CvConst(4), -4);
    EXPECT_EQ(OvlCallers::Cv(4), 24);
  }
}

TEST(Overloads, NonConstOfAConstPair) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL_OVERLOAD(int(int), Ovl::Cv).With(5).Return(-5);
  EXPECT_EQ(OvlCallers::Cv(5), -5);
  EXPECT_EQ(OvlCallers::CvConst(5), 35);
}

TEST(Overloads, RefQualified) {
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL_OVERLOAD(int() &&, Ovl::Ref).Return(-41);
  EXPECT_EQ(OvlCallers::RefR(), -41);
  EXPECT_EQ(OvlCallers::RefL(), 40);
}

TEST(Overloads, NoexceptIsKept) {
  MockItNow::Mocker mocker;
  auto spy = SPY_OVERLOAD(int(int) noexcept, Ovl::Nx);
  EXPECT_EQ(OvlCallers::Nx(6), 56);  // a spy calls the original
  ASSERT_EQ(spy.CallCount(), 1u);
  EXPECT_EQ(spy.Arg<0>(0), 6);
}

TEST(Overloads, NoexceptRefusesAThrow) {
  mockitnow_test::CollectFailures c;
  MockItNow::Mocker mocker;
  MOCKITNOW_EXPECT_CALL_OVERLOAD(int(int) noexcept, Ovl::Nx).Throw(1).AnyNumber();
  EXPECT_TRUE(mockitnow_test::Contains(c.All(), "is noexcept")) << c.All();
}

TEST(Overloads, SpyOfAFreeOverload) {
  MockItNow::Mocker mocker;
  auto spy = SPY_OVERLOAD(int(int), Pick);
  EXPECT_EQ(OvlCallers::Pick(7), 77);
  EXPECT_EQ(OvlCallers::PickD(), 71);  // another overload: not spied
  ASSERT_EQ(spy.CallCount(), 1u);
  EXPECT_EQ(spy.Arg<0>(0), 7);
}

// The standard library's sets hold member templates too (filebuf::open has
// one for filesystem paths, vector::insert one for iterator ranges): the
// selection must name exactly the member a static_cast names.
TEST(Overloads, StandardLibraryMembersAreSelected) {
  using Open = std::filebuf* (std::filebuf::*)(const char*, std::ios_base::openmode);
  EXPECT_TRUE(MockItNow::Overload<Open>(&std::filebuf::open) ==
              static_cast<Open>(&std::filebuf::open));
  using V = std::vector<int>;
  using Insert = V::iterator (V::*)(V::const_iterator, const int&);
  EXPECT_TRUE(MockItNow::Overload<Insert>(&V::insert) == static_cast<Insert>(&V::insert));
  using Size = V::size_type() const noexcept;
  EXPECT_TRUE(MockItNow::Overload<Size>(&V::size) == &V::size);
}

// A static function has no symbol a test can name, but its address can be
// registered: REGISTER(*ptr).
TEST(Overloads, StaticFunctionThroughAPointer) {
  const HiddenFn hidden = HiddenAddress();
  {
    MockItNow::Mocker mocker;
    REGISTER(*hidden);
    RECORD { EXPECT_RETURN(hidden(9), -9); }
    REPLAY { EXPECT_EQ(OvlCallers::Hidden(9), -9); }
  }
  EXPECT_EQ(OvlCallers::Hidden(9), 89);  // restored
}
