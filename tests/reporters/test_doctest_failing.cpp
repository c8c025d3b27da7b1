// doctest suite whose cases fail on purpose (failing_cases.h): its output must
// show each MockItNow failure as a doctest failure at the recorded file:line
// and each usage error as a failed test case (ctest reporters.doctest.failures).
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
#include <MockItNow/doctest.h>

#include "failing_cases.h"
