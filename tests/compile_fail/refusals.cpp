// Snippets that must NOT compile (except CASE 0, the control): each refusal
// must be a MockItNow static_assert, and the first error, so that a user
// reads our words before anything else (ctests compile_fail.*, checked by
// first_error.cmake).
#include <MockItNow/MockItNow.h>

#include <functional>
#include <string>

struct Handle;  // opaque: defined nowhere
int Use(Handle* h, int n);
int Create(int id, Handle** out);
int Single(int x);
int Printf(const char* format, ...);
struct Widget {
  int size;
  int Resize(int);
};

void Snippet(Handle* h) {
  MockItNow::Mocker mocker;
#if CASE == 0  // the control: the same declarations, used as they can be
  MOCKITNOW_EXPECT_CALL(Create).SetArg<1>(h).Return(0);
  RECORD { EXPECT_RETURN(Create(1, MockItNow::Out(h)), 0); }
  REGISTER_OVERLOAD(int(int), Single);
  REGISTER(Widget::Resize).DefaultReturn(1L);       // long converts to int
  RECORD { EXPECT_RETURN(Single(1), 'x'); }         // so does char
#elif CASE == 1  // SetArg<0> would write a Handle value through Handle*
  MOCKITNOW_EXPECT_CALL(Use).SetArg<0>(h);
#elif CASE == 2  // Out() would write a Handle value through Handle*
  RECORD { Use(MockItNow::Out(h), 1); }
#elif CASE == 3  // a signature the function does not have
  REGISTER_OVERLOAD(long(int), Single);
#elif CASE == 4  // noexcept asked for, not declared
  SPY_OVERLOAD(int(int) noexcept, Single);
#elif CASE == 5  // a variadic function
  REGISTER(Printf);
#elif CASE == 6  // a variadic function, as a spy
  SPY(Printf);
#elif CASE == 7  // a lambda object
  auto twice = [](int x) { return 2 * x; };
  REGISTER(twice);
#elif CASE == 8  // a std::function object
  std::function<int(int)> call = Single;
  MOCKITNOW_EXPECT_CALL(call);
#elif CASE == 9  // a data member
  REGISTER(Widget::size);
#elif CASE == 10  // a return value that is not the return type
  RECORD { EXPECT_RETURN(Single(1), std::string("one")); }
#elif CASE == 11  // the same, as the default
  REGISTER(Single).DefaultReturn("one");
#elif CASE == 12  // the same, in the direct API
  MOCKITNOW_EXPECT_CALL(Widget::Resize).Return(std::string("one"));
#endif
}
