// The verbs every expectation offers whatever its signature, written once:
// the record handle (CallHandle, what RECORD's EXPECT_* return) and the
// direct API's expectation (EXPECT_CALL's TypedExpectation) both take them
// from here, so the two APIs cannot drift apart. The verbs that need the
// signature (Return, SetArg<I>, With, Invoke) live with each API.
// Users must not use this header directly.
#ifndef MOCKITNOW_INTERNAL_VERBS_H_
#define MOCKITNOW_INTERNAL_VERBS_H_

#include <exception>
#include <utility>

#include "MockItNow/internal/model.h"

namespace MockItNow {
namespace internal {

// Self::VerbTarget() is the expectation the verbs act on, or null (a handle
// of a call that was not recorded: the verbs do nothing, the failure has
// been reported already).
template <class Self>
class CommonVerbs {
 public:
  // Throw `exception` when the call is made.
  template <class E>
  Self& Throw(E exception) {
    if (ExpectationBase* e = Target()) e->SetThrow(std::make_exception_ptr(std::move(exception)));
    return self();
  }
  // Run the real function when the call is made.
  Self& CallOriginal() {
    if (ExpectationBase* e = Target()) e->SetCallOriginal();
    return self();
  }
  // How many calls this expectation takes (internal::Cardinality):
  //   EXPECT_RETURN(queue.Pop(), 0).AtLeast(1).AtMost(3);
  Self& Times(unsigned n) {
    if (ExpectationBase* e = Target()) e->times.Exactly(n);
    return self();
  }
  Self& AtLeast(unsigned n) {
    if (ExpectationBase* e = Target()) e->times.AtLeast(n);
    return self();
  }
  Self& AtMost(unsigned n) {
    if (ExpectationBase* e = Target()) e->times.AtMost(n);
    return self();
  }
  Self& AnyNumber() {
    if (ExpectationBase* e = Target()) e->times.AnyNumber();
    return self();
  }

 private:
  Self& self() { return static_cast<Self&>(*this); }
  ExpectationBase* Target() { return self().VerbTarget(); }
};

}  // namespace internal
}  // namespace MockItNow

#endif  // MOCKITNOW_INTERNAL_VERBS_H_
