// Untyped core of a mocking session: registrations, expectations, phases and
// the per-thread state the thunk's dispatcher reads.
//
// Everything here is independent of any mocked signature so that it is
// compiled once, into the library (MockItNow/src/); the typed pieces
// (typed.h) derive from ExpectationBase and only add what needs the types.
// Users must not use this header directly.
//
// Its parts: model.h (registrations, expectations, signatures), thread_state.h
// (what the dispatcher reads per thread, hand-off and guard scopes) and
// session.h (a test's session and the functions compiled into the library).
#ifndef MOCKITNOW_INTERNAL_CORE_H_
#define MOCKITNOW_INTERNAL_CORE_H_

#include "MockItNow/internal/model.h"
#include "MockItNow/internal/session.h"
#include "MockItNow/internal/thread_state.h"

#endif  // MOCKITNOW_INTERNAL_CORE_H_
