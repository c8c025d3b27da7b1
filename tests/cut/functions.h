// Code under test for test_functions: free functions defined in an object
// linked straight into the test executable, in a static library and in a
// shared library, each called from another translation unit.
#ifndef MOCKITNOW_TESTS_CUT_FUNCTIONS_H_
#define MOCKITNOW_TESTS_CUT_FUNCTIONS_H_

#include <string>

// cut/functions_tu.cpp: an instrumented object file of the test executable.
namespace Tu {
int Scale(int x);  // x * 10
}  // namespace Tu

// cut/functions_static.cpp: in the static library mockitnow_cut_functions.
namespace Static {
int Triple(int x);                // 3 * x
std::string Label(int x);         // "label-<x>"
}  // namespace Static

// cut/functions_shared.cpp: in the shared library mockitnow_cut_shared.
namespace Shared {
int Square(int x);                // x * x
std::string Name(int x);          // "shared-<x>"
const void* SquareAddressInsideLibrary();  // &Square, taken inside the .so
int SumOfSquares(int n);          // cut/functions_shared_callers.cpp: sum Square(i), i < n
std::string NamePlusBang(int x);  // cut/functions_shared_callers.cpp: Name(x) + "!"
int Calls();                      // how many times the real Square ran
}  // namespace Shared

// cut/functions_callers.cpp: callers in the static library.
namespace FnCallers {
int ScalePlusOne(int x);          // Tu::Scale(x) + 1
int TriplePlusSquare(int x);      // Static::Triple(x) + Shared::Square(x)
std::string Labelled(int x);      // "[" + Static::Label(x) + "]"
}  // namespace FnCallers

// cut/functions_same_tu.cpp: a callee and its caller in ONE translation unit.
namespace SameTu {
int Constant();                   // 41, a plain function
int ConstantPlusOne();            // Constant() + 1, same TU
int Mockable();                   // 41, noinline + weak (MOCKITNOW_MOCKABLE)
int MockablePlusOne();            // Mockable() + 1, same TU
}  // namespace SameTu

#endif  // MOCKITNOW_TESTS_CUT_FUNCTIONS_H_
