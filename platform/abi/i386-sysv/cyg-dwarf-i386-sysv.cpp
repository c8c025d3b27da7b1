// i386 half of platform/backend/instrument-functions/cyg-dwarf.h: nothing to find. The arguments are
// still on the stack when the instrument-functions hook runs, so the typed
// trampoline reads them (mockitnow_cyg_stack_args = 1) and these are never
// called.
#include "platform/backend/instrument-functions/cyg-dwarf.h"

namespace MockItNow {
namespace internal {

std::shared_ptr<const void> CygArgsPlan(const unsigned char*, const unsigned char*,
                                        const ArgSpec*, std::size_t, bool,
                                        std::string* why) {
  *why = "i386 reads arguments from the stack";
  return nullptr;
}

bool CygArgsRead(const void*, const CygFrame&, ArgsCall*, std::string* why) {
  *why = "i386 reads arguments from the stack";
  return false;
}

}  // namespace internal
}  // namespace MockItNow
