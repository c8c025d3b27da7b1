// What the two halves of the x86-64 instrument-functions argument reader
// share: the plan made at registration from the DWARF
// (cyg-dwarf-x86_64-sysv.cpp) and read in each hook call
// (cyg-dwarf-eval-x86_64-sysv.cpp). Not installed.
#ifndef MOCKITNOW_PLATFORM_ABI_X86_64_SYSV_CYG_DWARF_PLAN_X86_64_SYSV_H_
#define MOCKITNOW_PLATFORM_ABI_X86_64_SYSV_CYG_DWARF_PLAN_X86_64_SYSV_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "platform/backend/instrument-functions/cyg-dwarf.h"

namespace MockItNow {
namespace internal {
namespace cyg_dwarf {

struct Op {
  std::uint8_t atom;
  std::uint64_t n1, n2;
  std::vector<unsigned char> block;  // DW_OP_implicit_value
};
using Expr = std::vector<Op>;

struct Piece {
  Expr expr;
  std::size_t size = 0;  // 0: the whole value (no DW_OP_piece)
};

struct Param {
  std::string label;  // "argument 1 (`b`)"
  ArgSpec spec;
  std::vector<Piece> pieces;
  std::size_t offset = 0;  // into ArgsCall::bytes (kValue)
};

struct Plan {
  std::uintptr_t ra = 0;  // the hook's return address the plan is for
  Expr frame_base;
  std::vector<Param> params;
};

// A DWARF register number's name, for messages.
const char* RegName(unsigned r);
// A DWARF operation MockItNow does not evaluate, in words.
std::string OpName(std::uint8_t op);

}  // namespace cyg_dwarf
}  // namespace internal
}  // namespace MockItNow

#endif  // MOCKITNOW_PLATFORM_ABI_X86_64_SYSV_CYG_DWARF_PLAN_X86_64_SYSV_H_
