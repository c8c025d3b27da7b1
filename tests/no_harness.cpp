// No test harness: a failure goes to stderr and the process exits non-zero.
// ctest checks both (tests/CMakeLists.txt).
#include <MockItNow/MockItNow.h>

#include "cut/basics.h"

int main() {
  MockItNow::Mocker mocker;
  REGISTER(Basics::Add);
  RECORD { EXPECT_RETURN(Basics::Add(1, 2), 3); }
  REPLAY {}  // the recorded call is never made
  return 0;
}
