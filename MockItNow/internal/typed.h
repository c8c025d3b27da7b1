// The typed half of MockItNow: everything that is a template on the mocked
// function's signature, gathered for Mocker.h. Each part has its own header:
//
//   values.h            which argument values can be kept, and equality
//   arg_matcher.h       how one argument is matched (value, any, predicate,
//                       another library's matcher)
//   return_value.h      values for Return/SetArg/Out: holders and the checks
//                       that refuse a value that would change on the way
//   expectation_args.h  an expectation's matching half (RECORD capture,
//                       comparison, printing, spy copies)
//   expectation.h       its action half (Return, Throw, Invoke, call-through)
//   trampoline.h        the function the thunk jumps to, per signature
//   fn_traits.h         what a function pointer type says, and the calling
//                       conventions a trampoline is declared with
//   signature.h         the SignatureInfo a registration is checked with
//
// Users must not use these headers directly.
#ifndef MOCKITNOW_INTERNAL_TYPED_H_
#define MOCKITNOW_INTERNAL_TYPED_H_

#include "MockItNow/Matchers.h"
#include "MockItNow/internal/arg_matcher.h"
#include "MockItNow/internal/expectation.h"
#include "MockItNow/internal/expectation_args.h"
#include "MockItNow/internal/fn_traits.h"
#include "MockItNow/internal/return_value.h"
#include "MockItNow/internal/signature.h"
#include "MockItNow/internal/trampoline.h"
#include "MockItNow/internal/values.h"

#endif  // MOCKITNOW_INTERNAL_TYPED_H_
