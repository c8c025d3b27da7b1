// Where the instrument-functions backend finds a function's arguments when
// its hook runs after the prologue: the DWARF location descriptions of the
// function's parameters, evaluated at the hook's return address. Implemented
// per ABI (platform/abi/x86_64-sysv/cyg-dwarf-x86_64-sysv.cpp; i386 needs none:
// its arguments are still on the stack).
#ifndef MOCKITNOW_PLATFORM_BACKEND_INSTRUMENT_FUNCTIONS_CYG_DWARF_H_
#define MOCKITNOW_PLATFORM_BACKEND_INSTRUMENT_FUNCTIONS_CYG_DWARF_H_

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "MockItNow/internal/backend/instrument_functions.h"  // ArgsCall
#include "MockItNow/internal/core.h"

namespace MockItNow {
namespace internal {

// The intercepted function's frame at the hook's return address, as the
// unwinder restores it. Only callee-saved registers survive the hook call.
struct CygFrame {
  std::uintptr_t pc = 0;    // the hook's return address, inside the function
  std::uintptr_t cfa = 0;   // the function's CFA
  std::uintptr_t sp = 0;    // its stack pointer at the hook call
  std::uintptr_t regs[16] = {};  // callee-saved, in mockitnow_cyg_dwarf_regs order
};

// At registration: finds the function starting at `entry` in the debug
// information and plans how to read its `n` parameters (`this` first for
// members) at `hook_ra`. Null, with `why`, when it cannot.
std::shared_ptr<const void> CygArgsPlan(const unsigned char* entry,
                                        const unsigned char* hook_ra,
                                        const ArgSpec* specs, std::size_t n,
                                        bool member, std::string* why);

// In the hook: fills `out` (ptr[], bytes) from `frame`. False, with `why`,
// when a value cannot be read in this call.
bool CygArgsRead(const void* plan, const CygFrame& frame, ArgsCall* out,
                 std::string* why);

}  // namespace internal
}  // namespace MockItNow

#endif  // MOCKITNOW_PLATFORM_BACKEND_INSTRUMENT_FUNCTIONS_CYG_DWARF_H_
