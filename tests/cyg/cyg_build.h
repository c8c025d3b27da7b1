// What the backend comparison suite (test_cyg_backend*.cpp) knows about the
// build it runs in: which backend, whether argument values are readable
// there, and what the compilers' DWARF leaves out. Shared by the suite's
// files, which are split so that it compiles in parallel.
#ifndef MOCKITNOW_TESTS_CYG_CYG_BUILD_H_
#define MOCKITNOW_TESTS_CYG_CYG_BUILD_H_

#include <string>

namespace cyg_build {
constexpr bool kCyg = MOCKITNOW_TEST_CYG;  // the instrument-functions backend
// fentry: always; instrument-functions: i386 (on the stack at the CFA), and
// x86-64 through the DWARF locations except with clang -O0 (refused).
#if defined(__clang__) && !defined(__OPTIMIZE__)
constexpr bool kDwarfArgs = false;
#else
constexpr bool kDwarfArgs = true;
#endif
// Inlined copies of registered functions are looked for (libdw for the target).
constexpr bool kInlinedCopiesChecked = MOCKITNOW_TEST_HAS_LIBDW;
constexpr bool kArgsReadable = !kCyg || sizeof(void*) == 4 || kDwarfArgs;
// What the compilers' -O2 DWARF leaves out after the hook call (x86-64).
#if defined(__clang__)
constexpr bool kGccDropsSplitStructs = false;
constexpr bool kClangHalvesPairs = kCyg && sizeof(void*) == 8 && kDwarfArgs;
#else
#if defined(__OPTIMIZE__)
constexpr bool kGccDropsSplitStructs = kCyg && sizeof(void*) == 8;
#else
constexpr bool kGccDropsSplitStructs = false;
#endif
constexpr bool kClangHalvesPairs = false;
#endif
// The hidden sret pointer has no DWARF location: x86-64 cannot return in memory.
constexpr bool kSretMockable = !kCyg || sizeof(void*) == 4;
constexpr const char kNeedsArgs[] = "needs the argument values";

inline bool Contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}
}  // namespace cyg_build

#endif  // MOCKITNOW_TESTS_CYG_CYG_BUILD_H_
