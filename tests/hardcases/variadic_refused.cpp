// Must NOT compile: registering a variadic function is refused with
// "variadic functions cannot be mocked" (ctest
// hardcases.variadic_refused_at_compile_time checks the message).
#include <MockItNow/MockItNow.h>

int Printf(const char* format, ...);

void Refused() {
  MockItNow::Mocker mocker;
  REGISTER(Printf);
}
