// Example (d): stub a C-style API with out-pointers. ChooseLayout() passes
// pointers to its own locals, which a test cannot know; the recorded call says
// instead what REPLAY writes through them:
//   MockItNow::Out(v)   in place of the pointer argument, or
//   .SetOut(index, v)   on the recorded call (index 0 = first argument).
// An out-argument is filled in, never compared.
#include <MockItNow/gtest.h>

#include "display.h"
#include "layout.h"

TEST(Layout, WideScreenWithOut) {
  MockItNow::Mocker mocker;
  REGISTER(GetWindowSize);
  RECORD {
    EXPECT_RETURN(GetWindowSize(7, MockItNow::Out(1920), MockItNow::Out(1080)), true);
  }
  REPLAY { EXPECT_EQ(ChooseLayout(7), "wide"); }
}

TEST(Layout, SmallWindowWithSetOut) {
  MockItNow::Mocker mocker;
  REGISTER(GetWindowSize);
  RECORD {
    int width = 0, height = 0;
    EXPECT_RETURN(GetWindowSize(7, &width, &height), true).SetOut(1, 640).SetOut(2, 480);
  }
  REPLAY { EXPECT_EQ(ChooseLayout(7), "compact"); }
}

TEST(Layout, PortraitIsNotWide) {
  MockItNow::Mocker mocker;
  REGISTER(GetWindowSize);
  RECORD {
    EXPECT_RETURN(GetWindowSize(3, MockItNow::Out(1600), MockItNow::Out(2560)), true);
  }
  REPLAY { EXPECT_EQ(ChooseLayout(3), "regular"); }
}

TEST(Layout, ClosedWindowFallsBack) {
  MockItNow::Mocker mocker;
  REGISTER(GetWindowSize);
  RECORD {
    // Nothing is written: accept whatever pointers the code passes.
    EXPECT_RETURN(GetWindowSize(9, nullptr, nullptr), false).IgnoreArg(1).IgnoreArg(2);
  }
  REPLAY { EXPECT_EQ(ChooseLayout(9), "fallback"); }
}
