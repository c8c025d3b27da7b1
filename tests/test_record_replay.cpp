// Record/replay: what RECORD captures and what REPLAY does with it.
#include <stdexcept>
#include <string>

#include "cut/basics.h"
#include "test_support.h"

using mockitnow_test::CollectFailures;
using Kind = MockItNow::Failure::Kind;

TEST(RecordReplay, RecordedReturnValueReachesCodeUnderTest) {
  MockItNow::Mocker mocker;
  REGISTER(Basics::Greet);
  RECORD { EXPECT_RETURN(Basics::Greet("ann"), std::string("mocked")); }
  REPLAY { EXPECT_EQ(Callers::Welcome("ann"), "mocked!"); }
}

TEST(RecordReplay, RecordCallsAreNotExecuted) {
  MockItNow::Mocker mocker;
  REGISTER(Inventory::Reserve);
  Inventory inv;
  RECORD {
    EXPECT_RETURN(inv.Reserve(1, "a"), true);
    EXPECT_RETURN(inv.Reserve(2, "b"), false);
  }
  EXPECT_EQ(inv.Count(1), 5);  // the real Reserve did not run
  REPLAY { EXPECT_EQ(Callers::ReserveTwo(inv), 1); }
}

TEST(RecordReplay, BareRecordedCallReturnsDefault) {
  MockItNow::Mocker mocker;
  REGISTER(Basics::Add);
  RECORD {
    Basics::Add(0, 0);
    Basics::Add(1, 1);
  }
  REPLAY { EXPECT_EQ(Callers::SumOfAdds(2), 0); }
}

TEST(RecordReplay, UnregisteredFunctionsRunForReal) {
  MockItNow::Mocker mocker;
  REGISTER(Basics::Greet);
  RECORD { EXPECT_RETURN(Basics::Greet("x"), std::string("y")); }
  REPLAY {
    EXPECT_EQ(Basics::Add(2, 3), 5);
    EXPECT_EQ(Basics::Greet("x"), "y");
    EXPECT_EQ(Basics::Twice(4), 8);
  }
}

TEST(RecordReplay, FunctionsAreRestoredAfterTheMocker) {
  {
    MockItNow::Mocker mocker;
    REGISTER(Basics::Add);
    RECORD { EXPECT_RETURN(Basics::Add(1, 2), 99); }
    REPLAY { EXPECT_EQ(Basics::Add(1, 2), 99); }
  }
  EXPECT_EQ(Basics::Add(1, 2), 3);
}

TEST(RecordReplay, SeveralMockersOneAfterAnother) {
  for (int round = 0; round < 5; ++round) {
    MockItNow::Mocker mocker;
    REGISTER(Basics::Twice);
    RECORD { EXPECT_RETURN(Basics::Twice(round), round * 100); }
    REPLAY { EXPECT_EQ(Basics::Twice(round), round * 100); }
  }
  EXPECT_EQ(Basics::Twice(3), 6);
}

TEST(RecordReplay, ExpectThrowWithAValueThrowsIt) {
  MockItNow::Mocker mocker;
  REGISTER(Basics::Greet);
  RECORD { EXPECT_THROW(Basics::Greet("bob"), std::runtime_error("no greeting")); }
  REPLAY {
    try {
      Callers::Welcome("bob");
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "no greeting");
    }
  }
}

TEST(RecordReplay, ExpectThrowWithATypeIsGoogleTests) {
  EXPECT_THROW(throw std::out_of_range("x"), std::out_of_range);
  EXPECT_THROW(throw std::out_of_range("x"), std::logic_error);
}

TEST(RecordReplay, OutParametersThroughOut) {
  MockItNow::Mocker mocker;
  REGISTER(Basics::ReadSize);
  RECORD {
    EXPECT_RETURN(Basics::ReadSize("img.png", MockItNow::Out(640), MockItNow::Out(480)),
                  true);
  }
  REPLAY { EXPECT_EQ(Callers::Area("img.png"), 640 * 480); }
}

TEST(RecordReplay, OutParametersThroughSetOut) {
  MockItNow::Mocker mocker;
  REGISTER(Basics::ReadSize);
  RECORD {
    int w = 0, h = 0;
    EXPECT_RETURN(Basics::ReadSize("a", &w, &h), true).SetOut(1, 3).SetOut(2, 7);
  }
  REPLAY { EXPECT_EQ(Callers::Area("a"), 21); }
}

// The record handle takes the direct API's spelling too (one set of verbs).
TEST(RecordReplay, OutParametersThroughSetArgAsInTheDirectApi) {
  MockItNow::Mocker mocker;
  REGISTER(Basics::ReadSize);
  RECORD {
    int w = 0, h = 0;
    EXPECT_RETURN(Basics::ReadSize("a", &w, &h), true).SetArg<1>(4).SetArg<2>(5).Times(2);
  }
  REPLAY {
    EXPECT_EQ(Callers::Area("a"), 20);
    EXPECT_EQ(Callers::Area("a"), 20);
  }
}

TEST(RecordReplay, IgnoredArgumentMatchesAnything) {
  MockItNow::Mocker mocker;
  REGISTER(Basics::Add);
  RECORD {
    EXPECT_RETURN(Basics::Add(0, 0), 10).IgnoreArg(1);
    EXPECT_RETURN(Basics::Add(0, 0), 20).IgnoreArgs();
  }
  REPLAY {
    EXPECT_EQ(Basics::Add(0, 12345), 10);
    EXPECT_EQ(Basics::Add(-1, -1), 20);
  }
}

TEST(RecordReplay, PredicateMatcher) {
  MockItNow::Mocker mocker;
  REGISTER(Basics::Greet);
  RECORD {
    EXPECT_RETURN(Basics::Greet(""), std::string("long"))
        .MatchArg(0, [](const std::string& s) { return s.size() > 3; }, "longer than 3");
  }
  REPLAY { EXPECT_EQ(Basics::Greet("abcdef"), "long"); }
}

TEST(RecordReplay, TimesRepeatsARecordedCall) {
  MockItNow::Mocker mocker;
  REGISTER(Basics::Add);
  RECORD { EXPECT_RETURN(Basics::Add(0, 0), 1).IgnoreArgs().Times(4); }
  REPLAY { EXPECT_EQ(Callers::SumOfAdds(4), 4); }
}

// The record handle has the direct API's cardinality verbs, AtMost among
// them: AtLeast(2).AtMost(3) takes 2 or 3 calls, and says so otherwise.
TEST(RecordReplay, AtLeastAndAtMostBoundARecordedCall) {
  CollectFailures c;
  for (int calls : {2, 3}) {
    MockItNow::Mocker mocker;
    REGISTER(Basics::Add);
    RECORD { EXPECT_RETURN(Basics::Add(0, 0), 1).IgnoreArgs().AtLeast(2).AtMost(3); }
    REPLAY { EXPECT_EQ(Callers::SumOfAdds(calls), calls); }
  }
  EXPECT_TRUE(c.failures.empty()) << c.All();
  for (int calls : {1, 4}) {
    MockItNow::Mocker mocker;
    REGISTER(Basics::Add);
    RECORD { EXPECT_RETURN(Basics::Add(0, 0), 1).IgnoreArgs().AtMost(3).AtLeast(2); }
    REPLAY { Callers::SumOfAdds(calls); }
  }
  ASSERT_EQ(c.failures.size(), 2u) << c.All();
  EXPECT_EQ(c.failures[0].kind, Kind::kMissingCall) << c.All();
  EXPECT_NE(c.failures[0].message.find("expected at least 2"), std::string::npos) << c.All();
  EXPECT_EQ(c.failures[1].kind, Kind::kTooManyCalls) << c.All();
}

TEST(RecordReplay, UnorderedModeAcceptsAnyOrder) {
  MockItNow::Mocker mocker;
  mocker.SetOrdered(false);
  REGISTER(Basics::Add);
  REGISTER(Basics::Twice);
  RECORD {
    EXPECT_RETURN(Basics::Add(1, 1), 2);
    EXPECT_RETURN(Basics::Twice(5), 50);
  }
  REPLAY {
    EXPECT_EQ(Basics::Twice(5), 50);
    EXPECT_EQ(Basics::Add(1, 1), 2);
  }
}

TEST(RecordReplay, OrderedModeReportsWrongOrder) {
  CollectFailures failures;
  {
    MockItNow::Mocker mocker;
    REGISTER(Basics::Add);
    REGISTER(Basics::Twice);
    RECORD {
      EXPECT_RETURN(Basics::Add(1, 1), 2);
      EXPECT_RETURN(Basics::Twice(5), 50);
    }
    REPLAY {
      Basics::Twice(5);
      Basics::Add(1, 1);
    }
  }
  EXPECT_TRUE(failures.Has(Kind::kWrongOrder)) << failures.All();
}

TEST(RecordReplay, DefaultReturnAtRegistration) {
  MockItNow::Mocker mocker;
  REGISTER(Basics::Twice).DefaultReturn(7);
  RECORD {}
  REPLAY {
    EXPECT_EQ(Basics::Twice(1), 7);
    EXPECT_EQ(Basics::Twice(2), 7);
  }
}

TEST(RecordReplay, DefaultThrowAtRegistration) {
  MockItNow::Mocker mocker;
  REGISTER(Basics::Twice).DefaultThrow(std::invalid_argument("bad"));
  RECORD {}
  REPLAY { EXPECT_THROW(Basics::Twice(1), std::invalid_argument); }
}

TEST(RecordReplay, DefaultCallOriginalAtRegistration) {
  MockItNow::Mocker mocker;
  auto twice = REGISTER(Basics::Twice).DefaultCallOriginal();
  RECORD { EXPECT_RETURN(Basics::Twice(100), -1); }
  REPLAY {
    EXPECT_EQ(Basics::Twice(100), -1);  // recorded
    EXPECT_EQ(Basics::Twice(21), 42);   // default: the real function
  }
  EXPECT_EQ(twice.CallCount(), 2u);
}

TEST(RecordReplay, CallThroughRunsTheOriginal) {
  MockItNow::Mocker mocker;
  REGISTER(Basics::Greet);
  RECORD { EXPECT_CALL_THROUGH(Basics::Greet("zed")); }
  REPLAY { EXPECT_EQ(Callers::Welcome("zed"), "hello zed!"); }
}

TEST(RecordReplay, CallCountsAreKept) {
  MockItNow::Mocker mocker;
  auto add = REGISTER(Basics::Add);
  RECORD { EXPECT_RETURN(Basics::Add(0, 0), 0).IgnoreArgs().Times(3); }
  REPLAY { Callers::SumOfAdds(3); }
  EXPECT_EQ(add.CallCount(), 3u);
  EXPECT_EQ(mocker.CallCount(&Basics::Add), 3u);
}

TEST(RecordReplay, LastCallConfiguresABareRecordedCall) {
  MockItNow::Mocker mocker;
  REGISTER(Basics::Log);
  RECORD {
    Basics::Log("anything");
    LAST_CALL().IgnoreArg(0).Times(2);
  }
  REPLAY {
    Basics::Log("one");
    Basics::Log("two");
  }
}

TEST(RecordReplay, CStringArgumentsCompareByContent) {
  MockItNow::Mocker mocker;
  REGISTER(Basics::Log);
  RECORD { Basics::Log("hello"); }
  std::string s = "hel";
  s += "lo";
  REPLAY { Basics::Log(s.c_str()); }
}

// A C string is copied when it is recorded: the caller's buffer may be gone
// by REPLAY (issue 13: the pointer was kept, and REPLAY read freed memory).
TEST(RecordReplay, RecordedCStringIsCopiedAtRecordTime) {
  mockitnow_test::CollectFailures c;
  {
    MockItNow::Mocker mocker;
    REGISTER(Basics::Log);
    RECORD {
      std::string path = "/tmp/recorded.cfg";
      Basics::Log(path.c_str());
      path.assign("/tmp/other.cfg");  // overwrites the recorded buffer
    }
    REPLAY { Basics::Log("/tmp/other.cfg"); }
  }
  ASSERT_TRUE(c.Has(MockItNow::Failure::Kind::kWrongArguments)) << c.All();
  EXPECT_TRUE(mockitnow_test::Contains(c.All(), "\"/tmp/recorded.cfg\"")) << c.All();
}

TEST(RecordReplay, RecordedCStringMatchesAfterItsBufferIsGone) {
  MockItNow::Mocker mocker;
  REGISTER(Basics::Log);
  RECORD {
    std::string* path = new std::string("/etc/app.cfg");
    Basics::Log(path->c_str());
    delete path;
  }
  REPLAY { Basics::Log("/etc/app.cfg"); }
}
