// Catch2 suite whose cases fail on purpose (failing_cases.h): its output must
// show each MockItNow failure as a Catch2 failure at the recorded file:line
// and each usage error as a failed test case (ctest reporters.catch2.failures).
#define CATCH_CONFIG_MAIN
// Wide enough that no message is wrapped: where Catch2 wraps a line depends
// on the length of the checkout's path, which the golden does not contain
// (CheckGolden.cmake shortens the separator lines this makes as wide).
#define CATCH_CONFIG_CONSOLE_WIDTH 1000
#include <catch2/catch.hpp>
#include <MockItNow/catch2.h>

#include "failing_cases.h"
