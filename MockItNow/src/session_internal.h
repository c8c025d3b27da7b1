// What the library's own source files share and nothing else sees: the
// dispatcher's global state (dispatch.cpp) as the registrations and the
// Mocker's end use it, and the location format of every message. Not
// installed: no header a user includes reaches it.
#ifndef MOCKITNOW_SRC_SESSION_INTERNAL_H_
#define MOCKITNOW_SRC_SESSION_INTERNAL_H_

#include <chrono>
#include <cstddef>
#include <string>
#include <thread>

#include "MockItNow/internal/core.h"

namespace MockItNow {
namespace internal {

// dispatch.cpp: mockitnow_active counts the sessions with a registration.
void ActiveAdd(int delta);

// dispatch.cpp: the thunk's pre-dispatch filter, per registered hook site.
void FilterAdd(const void* site);
void FilterRemove(const void* site);

// dispatch.cpp: takes back every answer the thunks give in place for `s`
// (mockitnow_fast_answer, mockitnow_site_answer), and has the next call of
// each such function decide again. Called for every change that could make such
// an answer differ from what the trampoline would do: a phase, an
// expectation added, a default behaviour touched, a registration bound or
// ended, InterceptAllThreads.
void FastAnswersChanged(Session* s);

// dispatch.cpp: the answer slot of the fast-redirect stub that answers
// `r`'s calls for `s` (what its entry is given in r11), or null.
const void* FastAnswerSlotOf(const Registration* r, const Session* s);

// replay_in_place.cpp: the steps of an ordered replay the thunk answers
// itself (mockitnow_replay_next). Changed: `s`'s are taken back until its
// next call through C++ builds them again (FastAnswersChanged calls it).
// Ended: `s` no longer owns them (Session::Shutdown).
void ReplayInPlaceChanged(Session* s);
void ReplayInPlaceEnded(Session* s);

// dispatch.cpp: waits until every call from another thread that may have
// found a just-unpublished session holds its registration's in_flight
// count; false if `until` passed first.
bool WaitForPins(std::chrono::steady_clock::time_point until);

// How long a Mocker's end waits for calls on other threads to leave its
// mocks: MOCKITNOW_END_TIMEOUT_MS, default 10 s.
std::chrono::milliseconds EndTimeout();

// A session that cannot be freed, kept (reachable, never touched again).
void Keep(Session* s);

// This thread's session if it is live; forgets one that ended elsewhere.
Session* LiveSession(ThreadState& ts);

// Polls `done` until it holds (true) or `until` passes (false), without
// keeping a core busy that the awaited thread may need.
template <class Done>
bool WaitUntil(Done done, std::chrono::steady_clock::time_point until) {
  for (unsigned spins = 0; !done(); ++spins) {
    if (std::chrono::steady_clock::now() > until) return false;
    if (spins < 10)
      std::this_thread::yield();
    else
      std::this_thread::sleep_for(std::chrono::microseconds(20));
  }
  return true;
}

// registration.cpp: whether registrations of `s` take the fast redirect
// (Mocker::SetFastRedirect).
void SetFast(const Session* s, bool on);

// "file:line", as every message prints a source location.
std::string Loc(const SourceLoc& l);

// messages.cpp: the failure texts. `actual`: the call's printed arguments.
std::string WrongOrderText(const Registration* reg, const std::string& actual,
                           const ExpectationBase& later_match, const ExpectationBase* pending);
std::string WrongArgumentsText(const Registration* reg, const std::string& actual,
                               const ExpectationBase& closest, const std::string& why);
std::string TooManyCallsText(const Registration* reg, const std::string& actual,
                             unsigned expected_calls, const ExpectationBase& last);
std::string UnexpectedCallText(const Registration* reg, const std::string& actual);
std::string MissingCallText(const ExpectationBase& e);

}  // namespace internal
}  // namespace MockItNow

#endif  // MOCKITNOW_SRC_SESSION_INTERNAL_H_
