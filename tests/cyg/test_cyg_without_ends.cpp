// A test translation unit compiled without the instrument-functions
// backend's typed ends, as a build that includes MockItNow's headers without
// linking the MockItNow::MockItNow target (and so without its compile
// definition) would be: registering must fail and say how to fix it, never
// arm a function whose hook would have nowhere to resume.
//
// Only this executable instantiates MockItNow for unsigned char(unsigned
// char), so its signature's MakeSignatureInfo is the one without ends.
#undef MOCKITNOW_BACKEND_INSTRUMENT_FUNCTIONS
#include <gtest/gtest.h>

#include "MockItNow/MockItNow.h"
#include "cut/cyg_cut.h"
#include "test_support.h"

using mockitnow_test::Contains;

TEST(CygWithoutEnds, RegistrationSaysWhichDefinitionIsMissing) {
  MockItNow::Mocker mocker;
  try {
    REGISTER(Cyg::Halve);
    ADD_FAILURE() << "registration accepted a signature without the backend's typed ends";
  } catch (const MockItNow::UsageError& e) {
    EXPECT_TRUE(Contains(e.what(), "Cyg::Halve")) << e.what();
    EXPECT_TRUE(Contains(e.what(), "MOCKITNOW_BACKEND_INSTRUMENT_FUNCTIONS")) << e.what();
    EXPECT_TRUE(Contains(e.what(), "MockItNow::MockItNow")) << e.what();
  }
  EXPECT_EQ(Cyg::Halve(10), 5);  // not registered: the real body
}
