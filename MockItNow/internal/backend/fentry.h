// The fentry backend's typed ends: none. Its thunk jumps straight to
// Trampoline::Call with the caller's registers and stack, so a registration
// needs nothing from the signature beyond the trampoline (SignatureInfo::target).
// Users must not use this header directly.
#ifndef MOCKITNOW_INTERNAL_BACKEND_FENTRY_H_
#define MOCKITNOW_INTERNAL_BACKEND_FENTRY_H_

#include "MockItNow/internal/model.h"

namespace MockItNow {
namespace internal {

// SignatureInfo::backend_ends for the trampoline `Tramp`.
template <class Tramp>
const BackendEnds* EndsOf(Tramp*) {
  return nullptr;
}

}  // namespace internal
}  // namespace MockItNow

#endif  // MOCKITNOW_INTERNAL_BACKEND_FENTRY_H_
