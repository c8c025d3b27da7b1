// MockItNow: mock any free or member function of instrumented code.
//
// The umbrella header. Include it in test files (never in the code under
// test), link MockItNow::MockItNow, and build the code under test with
// mockitnow_instrument(<target>).
//
//   #include <MockItNow/gtest.h>   // this header + Google Test reporting
//
//   TEST(Checkout, ChargesTheCard) {
//     MockItNow::Mocker mocker;
//     REGISTER(Payment::Charge);
//     RECORD {
//       EXPECT_RETURN(Payment::Charge("4111", 1999), true);
//     }
//     REPLAY {
//       EXPECT_TRUE(Checkout(cart));
//     }
//   }                                    // verified here
//
// Every macro exists with the MOCKITNOW_ prefix; the short names (REGISTER,
// RECORD, REPLAY, EXPECT_RETURN, EXPECT_THROW, ...) are aliases defined at the
// end of this file unless MOCKITNOW_NO_SHORT_NAMES is defined.
//
// EXPECT_THROW and Google Test: the short EXPECT_THROW(a, b) accepts both
// meanings. When `b` is an exception *value* (`std::runtime_error("disk")`,
// a variable) it is MockItNow's: record call `a`, which will throw `b`. When
// `b` is a *type* (`std::runtime_error`) it is Google Test's: run statement
// `a` and expect it to throw that type. So that the include order never
// matters, this header includes <gtest/gtest.h> first when it is available
// (declarations only: nothing needs linking unless used), which makes a
// later #include of it a no-op; define MOCKITNOW_NO_GTEST to prevent that.
#ifndef MOCKITNOW_MOCKITNOW_H_
#define MOCKITNOW_MOCKITNOW_H_

#if !defined(MOCKITNOW_NO_GTEST) && defined(__has_include)
#if __has_include(<gtest/gtest.h>)
#include <gtest/gtest.h>
#endif
#endif

#include "MockItNow/Matchers.h"
#include "MockItNow/Mocker.h"
#include "MockItNow/Reporter.h"

// Marks a function of the code under test that must stay mockable at -O2 even
// when callers in its own translation unit could inline it, fold its constant
// result or assume it never throws. Expands to noinline + weak: a weak
// definition may be replaced at link time, so the optimiser must call it.
// It also switches off tail calls inside the function: otherwise gcc and
// clang turn a self-recursive call (even `n * f(n - 1)`) into a loop that
// never reaches the hook, weak or not.
//
//   MOCKITNOW_MOCKABLE int Tariff(int zone) { return zone * 3; }
//
// Windows (PE): GNU ld leaves a weak definition undefined, so gcc gets
// noipa there: callers keep the call and its result, but gcc's front end
// still treats a body that cannot throw as nothrow, so a same-file caller's
// destructors are skipped when the mock throws (define such a function in
// another file than its callers). clang has no such attribute and keeps
// weak: link with lld (-fuse-ld=lld), or GNU ld fails with "undefined
// reference" (never a silent bypass).
#if defined(__clang__)
#define MOCKITNOW_MOCKABLE __attribute__((noinline, weak, disable_tail_calls))
#elif defined(__GNUC__) && defined(_WIN32)
#define MOCKITNOW_MOCKABLE \
  __attribute__((noinline, noipa, optimize("no-optimize-sibling-calls")))
#elif defined(__GNUC__)
#define MOCKITNOW_MOCKABLE \
  __attribute__((noinline, weak, optimize("no-optimize-sibling-calls")))
#else
#define MOCKITNOW_MOCKABLE __attribute__((noinline, weak))
#endif

// ---- registration ----------------------------------------------------------

// REGISTER(Config::Load), REGISTER(Inventory::Reserve), REGISTER(Max<int>).
// Returns a handle: REGISTER(Clock::Now).DefaultReturn(42);
#define MOCKITNOW_REGISTER(fn)                                                  \
  ::MockItNow::internal::CurrentMocker("REGISTER(" #fn ")", __FILE__, __LINE__) \
      .Register(&fn, #fn, __FILE__, __LINE__)

// REGISTER_OVERLOAD(int(const std::string&), Parse)
#define MOCKITNOW_REGISTER_OVERLOAD(signature, fn)                              \
  ::MockItNow::internal::CurrentMocker("REGISTER_OVERLOAD(" #fn ")", __FILE__,  \
                                       __LINE__)                                \
      .Register(::MockItNow::Overload<signature>(&fn), #fn, __FILE__, __LINE__)

// REGISTER_SYMBOL(int(const char*), "parse_header"): a function with internal
// linkage (`static`, an anonymous namespace, a member of a class defined in a
// .cpp) found by name in the symbol tables of the loaded modules, then the
// same as REGISTER. "parser.cpp:parse_header" picks one translation unit when
// several have a function of that name; the name is matched demangled and
// without parameters ("ns::parse" also finds "ns::(anonymous
// namespace)::parse"), or with them ("parse(int)"). Where the code under test
// has debug information, the signature given is checked against it.
//   auto parse = REGISTER_SYMBOL(int(const char*), "parser.cpp:parse_header");
//   parse.DefaultReturn(-1);                     // a Registered handle
//   RECORD { EXPECT_RETURN(parse.Function()("v1"), 2); }
#define MOCKITNOW_REGISTER_SYMBOL(signature, symbol)                            \
  ::MockItNow::internal::CurrentMocker("REGISTER_SYMBOL(" #symbol ")", __FILE__, \
                                       __LINE__)                                \
      .RegisterSymbol<signature>(symbol, __FILE__, __LINE__)

// REGISTER_VIRTUAL(store, FileStore::Save): the implementation `store` uses.
#define MOCKITNOW_REGISTER_VIRTUAL(object, fn)                                  \
  ::MockItNow::internal::CurrentMocker("REGISTER_VIRTUAL(" #fn ")", __FILE__,   \
                                       __LINE__)                                \
      .RegisterVirtual(object, &fn, #fn, __FILE__, __LINE__)

// ---- record / replay ---------------------------------------------------------

// RECORD { calls... }: calls to registered functions are captured with their
// arguments and not executed.
#define MOCKITNOW_RECORD                                                         \
  for (::MockItNow::internal::PhaseScope mockitnow_phase_(                       \
           ::MockItNow::internal::Phase::kRecord, __FILE__, __LINE__);           \
       mockitnow_phase_.Once();)

// REPLAY { code under test }: each call to a registered function is checked
// against the recording; the block's end verifies that none is missing.
#define MOCKITNOW_REPLAY                                                         \
  for (::MockItNow::internal::PhaseScope mockitnow_phase_(                       \
           ::MockItNow::internal::Phase::kReplay, __FILE__, __LINE__);           \
       mockitnow_phase_.Once();)

// Inside RECORD: expect `call` and make it return `value` in REPLAY.
//   EXPECT_RETURN(config.Get("port"), 8080).Times(2);
#define MOCKITNOW_EXPECT_RETURN(call, ...)                                       \
  ::MockItNow::internal::RecordCall(                                             \
      __FILE__, __LINE__, #call, [&]() -> decltype(auto) { return call; })       \
      .Return(__VA_ARGS__)

// Inside RECORD: expect `call` and make it throw a copy of `exception`.
//   MOCKITNOW_EXPECT_THROW(db.Open("x"), std::runtime_error("no disk"));
#define MOCKITNOW_EXPECT_THROW(call, ...)                                        \
  ::MockItNow::internal::RecordThrow(__FILE__, __LINE__, #call,                  \
                                     [&]() { call; }, __VA_ARGS__)

// Inside RECORD: expect `call` and run the real function when it is replayed.
#define MOCKITNOW_EXPECT_CALL_THROUGH(call)                                      \
  ::MockItNow::internal::RecordCall(                                             \
      __FILE__, __LINE__, #call, [&]() -> decltype(auto) { return call; })       \
      .CallOriginal()

// Settings for the most recent call recorded on this thread:
//   RECORD { Render(frame, nullptr); MOCKITNOW_LAST_CALL().IgnoreArg(1); }
#define MOCKITNOW_LAST_CALL() ::MockItNow::internal::LastCall(__FILE__, __LINE__)

// ---- direct expectations (Google Mock style) -------------------------------

// MOCKITNOW_EXPECT_CALL(Config::Load).With("app.cfg").Return(7).Times(2);
#define MOCKITNOW_EXPECT_CALL(fn)                                                \
  ::MockItNow::internal::CurrentMocker("EXPECT_CALL(" #fn ")", __FILE__,         \
                                       __LINE__)                                 \
      .Expect(&fn, #fn, __FILE__, __LINE__)

// auto spy = MOCKITNOW_SPY(Audit::Write); ... spy.CallCount(), spy.Arg<0>(0)
#define MOCKITNOW_SPY(fn)                                                        \
  ::MockItNow::internal::CurrentMocker("SPY(" #fn ")", __FILE__, __LINE__)       \
      .MakeSpy(&fn, #fn, __FILE__, __LINE__)

// The same for one overload (the signature as in REGISTER_OVERLOAD):
//   MOCKITNOW_EXPECT_CALL_OVERLOAD(int(const std::string&), Parse).Return(7);
//   auto spy = MOCKITNOW_SPY_OVERLOAD(void(int) const, Audit::Write);
#define MOCKITNOW_EXPECT_CALL_OVERLOAD(signature, fn)                           \
  ::MockItNow::internal::CurrentMocker("EXPECT_CALL_OVERLOAD(" #fn ")",         \
                                       __FILE__, __LINE__)                      \
      .Expect(::MockItNow::Overload<signature>(&fn), #fn, __FILE__, __LINE__)
#define MOCKITNOW_SPY_OVERLOAD(signature, fn)                                   \
  ::MockItNow::internal::CurrentMocker("SPY_OVERLOAD(" #fn ")", __FILE__,       \
                                       __LINE__)                                \
      .MakeSpy(::MockItNow::Overload<signature>(&fn), #fn, __FILE__, __LINE__)

// The EXPECT_THROW that serves MockItNow and Google Test (see the top).
#define MOCKITNOW_TYPE_OR_VALUE_(x) \
  ((x) + ::MockItNow::internal::TypeOrValue<__typeof__(x)>{})
#define MOCKITNOW_EXPECT_THROW_ANY(statement, exception)                         \
  do {                                                                           \
    if constexpr (::MockItNow::internal::IsValueBox<                             \
                      decltype(MOCKITNOW_TYPE_OR_VALUE_(exception))>::value) {   \
      ::MockItNow::internal::RecordThrow(                                        \
          __FILE__, __LINE__, #statement, [&]() { statement; },                  \
          ::MockItNow::internal::ValueOf(MOCKITNOW_TYPE_OR_VALUE_(exception)));  \
    } else {                                                                     \
      ::MockItNow::internal::ExpectThrowType<__typeof__(exception)>(             \
          __FILE__, __LINE__, #statement, #exception, [&]() { statement; });     \
    }                                                                            \
  } while (0)

namespace MockItNow {
namespace internal {
CallHandle LastCall(const char* file, int line);
}  // namespace internal
}  // namespace MockItNow

// ---- short names -------------------------------------------------------------
#ifndef MOCKITNOW_NO_SHORT_NAMES
#define REGISTER(fn) MOCKITNOW_REGISTER(fn)
#define REGISTER_OVERLOAD(signature, fn) MOCKITNOW_REGISTER_OVERLOAD(signature, fn)
#define REGISTER_VIRTUAL(object, fn) MOCKITNOW_REGISTER_VIRTUAL(object, fn)
#define REGISTER_SYMBOL(signature, symbol) MOCKITNOW_REGISTER_SYMBOL(signature, symbol)
#define RECORD MOCKITNOW_RECORD
#define REPLAY MOCKITNOW_REPLAY
#define EXPECT_RETURN(call, ...) MOCKITNOW_EXPECT_RETURN(call, __VA_ARGS__)
#define EXPECT_CALL_THROUGH(call) MOCKITNOW_EXPECT_CALL_THROUGH(call)
#define LAST_CALL() MOCKITNOW_LAST_CALL()
#define SPY(fn) MOCKITNOW_SPY(fn)
#define SPY_OVERLOAD(signature, fn) MOCKITNOW_SPY_OVERLOAD(signature, fn)
#ifdef EXPECT_THROW
#undef EXPECT_THROW  // Google Test's; the replacement keeps its meaning
#endif
#define EXPECT_THROW(statement, exception) \
  MOCKITNOW_EXPECT_THROW_ANY(statement, exception)
#endif  // MOCKITNOW_NO_SHORT_NAMES

#endif  // MOCKITNOW_MOCKITNOW_H_
