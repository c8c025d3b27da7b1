// Code under test in a shared library (libmockitnow_cyg_cut_shared.so):
// the function and its caller are in different TUs of the library.
#ifndef MOCKITNOW_TESTS_CYG_CUT_CYG_SHARED_H_
#define MOCKITNOW_TESTS_CYG_CUT_CYG_SHARED_H_

#include <string>

namespace CygShared {
int Scale(int x, int k);                    // x * k
std::string Label(const std::string& s);    // "[" + s + "]" (returned in memory)
int ScaleTwice(int x);                      // Scale(x, 2) + Scale(x, 3), other TU
std::size_t LabelLength(const std::string& s);  // Label(s).size(), other TU
}  // namespace CygShared

#endif  // MOCKITNOW_TESTS_CYG_CUT_CYG_SHARED_H_
