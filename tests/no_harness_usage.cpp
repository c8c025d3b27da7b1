// No test harness, and a usage error: registering a function that was built
// without instrumentation. MockItNow must print why and exit with status 1
// (tests/CMakeLists.txt checks the text and the status), not end in
// std::terminate.
#include <MockItNow/MockItNow.h>

#include "cut/basics.h"

int main() {
  MockItNow::Mocker mocker;
  REGISTER(NotInstrumented);  // throws MockItNow::UsageError
  return 0;
}
