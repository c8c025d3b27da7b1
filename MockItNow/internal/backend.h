// Which backend's typed ends each mocked signature carries, chosen by the
// build: the MockItNow target defines MOCKITNOW_BACKEND_INSTRUMENT_FUNCTIONS
// for its consumers when it is built with MOCKITNOW_BACKEND=
// instrument-functions. A fentry build (the default) instantiates nothing of
// that backend. This is the one place in MockItNow/ that looks at the backend.
// Users must not use this header directly.
#ifndef MOCKITNOW_INTERNAL_BACKEND_H_
#define MOCKITNOW_INTERNAL_BACKEND_H_

#if defined(MOCKITNOW_BACKEND_INSTRUMENT_FUNCTIONS)
#include "MockItNow/internal/backend/instrument_functions.h"
#else
#include "MockItNow/internal/backend/fentry.h"
#endif

#endif  // MOCKITNOW_INTERNAL_BACKEND_H_
