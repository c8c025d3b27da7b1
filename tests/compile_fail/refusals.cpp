// Snippets that must NOT compile (except CASE 0, the control): each refusal
// of issue 17 must be a MockItNow static_assert, and the first error, so
// that a user reads our words before anything else (ctests compile_fail.*,
// checked by first_error.cmake).
#include <MockItNow/MockItNow.h>

struct Handle;  // opaque: defined nowhere
int Use(Handle* h, int n);
int Create(int id, Handle** out);
int Single(int x);

void Snippet(Handle* h) {
  MockItNow::Mocker mocker;
#if CASE == 0  // the control: the same declarations, used as they can be
  MOCKITNOW_EXPECT_CALL(Create).SetArg<1>(h).Return(0);
  RECORD { EXPECT_RETURN(Create(1, MockItNow::Out(h)), 0); }
  REGISTER_OVERLOAD(int(int), Single);
#elif CASE == 1  // SetArg<0> would write a Handle value through Handle*
  MOCKITNOW_EXPECT_CALL(Use).SetArg<0>(h);
#elif CASE == 2  // Out() would write a Handle value through Handle*
  RECORD { Use(MockItNow::Out(h), 1); }
#elif CASE == 3  // a signature the function does not have
  REGISTER_OVERLOAD(long(int), Single);
#elif CASE == 4  // noexcept asked for, not declared
  SPY_OVERLOAD(int(int) noexcept, Single);
#endif
}
