// x86-64 argument reading for the instrument-functions backend, in the hook:
// evaluates each parameter's DWARF location (planned at registration by
// cyg-dwarf-x86_64-sysv.cpp) against the frame the unwinder restored, and
// copies the values. Nothing is allocated on a call's path but the
// evaluator's small stack.
#include <dwarf.h>
#include <sys/uio.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <vector>

#include "platform/abi/x86_64-sysv/cyg-dwarf-plan-x86_64-sysv.h"

namespace MockItNow {
namespace internal {
namespace cyg_dwarf {

const char* RegName(unsigned r) {
  static const char* const kNames[] = {"rax", "rdx", "rcx", "rbx", "rsi", "rdi",
                                       "rbp", "rsp", "r8",  "r9",  "r10", "r11",
                                       "r12", "r13", "r14", "r15", "rip"};
  if (r < 17) return kNames[r];
  if (r < 33) {
    static const char* const kXmm[] = {"xmm0", "xmm1", "xmm2",  "xmm3",  "xmm4",  "xmm5",
                                       "xmm6", "xmm7", "xmm8",  "xmm9",  "xmm10", "xmm11",
                                       "xmm12", "xmm13", "xmm14", "xmm15"};
    return kXmm[r - 17];
  }
  return "a vector or x87 register";
}

std::string OpName(std::uint8_t op) {
  switch (op) {
    case DW_OP_entry_value: case DW_OP_GNU_entry_value:
      return "DW_OP_entry_value (the value the register had on entry, which is gone)";
    case DW_OP_bit_piece: return "DW_OP_bit_piece";
    case DW_OP_implicit_pointer: case DW_OP_GNU_implicit_pointer:
      return "DW_OP_implicit_pointer";
    default: {
      char buf[48];
      std::snprintf(buf, sizeof buf, "DWARF operation 0x%02x", op);
      return buf;
    }
  }
}

}  // namespace cyg_dwarf

namespace {

using namespace cyg_dwarf;

// Index into CygFrame::regs (rbx rbp r12 r13 r14 r15, as in
// cyg-x86_64-sysv.S), -2 for rsp, -1 for a register the hook call clobbers.
int FrameReg(unsigned r) {
  switch (r) {
    case 3: return 0;
    case 6: return 1;
    case 12: case 13: case 14: case 15: return static_cast<int>(r) - 10;
    case 7: return -2;
    default: return -1;
  }
}

// Reads `n` bytes of this process's memory; false where it is not mapped.
bool ReadMemory(std::uintptr_t from, void* to, std::size_t n) {
  iovec local{to, n};
  iovec remote{reinterpret_cast<void*>(from), n};
  return process_vm_readv(getpid(), &local, 1, &remote, 1, 0) == static_cast<ssize_t>(n);
}

// The result of one piece: a memory address, a register's value, or a value.
struct Located {
  enum { kMemory, kRegister, kValue, kBlock } kind;
  std::uint64_t value;
  const std::vector<unsigned char>* block;
};

class Evaluator {
 public:
  Evaluator(const Plan& plan, const CygFrame& f) : plan_(plan), f_(f) {}

  bool Reg(unsigned r, std::uint64_t* v, std::string* why) const {
    int i = FrameReg(r);
    if (i == -2) {
      *v = f_.sp;
      return true;
    }
    if (i < 0) {
      *why = std::string("is in ") + RegName(r) + " at the hook, which the hook call clobbers";
      return false;
    }
    *v = f_.regs[i];
    return true;
  }

  bool Eval(const Expr& e, Located* out, std::string* why) const {
    Stack st;
    for (const Op& o : e) {
      bool done = false;
      if (!Step(o, st, out, &done, why)) return false;
      if (done) return true;
    }
    if (!Need(st, 1, why)) return false;
    *out = {Located::kMemory, st.back(), nullptr};
    return true;
  }

 private:
  using Stack = std::vector<std::uint64_t>;

  static bool Need(const Stack& st, std::size_t k, std::string* why) {
    if (st.size() >= k) return true;
    *why = "has a malformed DWARF location (stack underflow)";
    return false;
  }

  // One operation of a location expression on the stack `st`; `*done` when
  // it names the location itself (a register, a value, an implicit block).
  // The operations come in families, one helper each; what no family takes
  // is refused by name, so a parameter is never read from a wrong place.
  bool Step(const Op& o, Stack& st, Located* out, bool* done, std::string* why) const {
    const std::uint8_t a = o.atom;
    if (a >= DW_OP_lit0 && a <= DW_OP_lit31) {
      st.push_back(a - DW_OP_lit0);
      return true;
    }
    if ((a >= DW_OP_reg0 && a <= DW_OP_reg31) || a == DW_OP_regx)
      return InRegister(o, out, done, why);
    if ((a >= DW_OP_breg0 && a <= DW_OP_breg31) || a == DW_OP_bregx)
      return PushRegisterPlus(o, st, why);
    switch (a) {
      case DW_OP_addr: case DW_OP_const1u: case DW_OP_const1s: case DW_OP_const2u:
      case DW_OP_const2s: case DW_OP_const4u: case DW_OP_const4s: case DW_OP_const8u:
      case DW_OP_const8s: case DW_OP_constu: case DW_OP_consts:
        st.push_back(o.n1);  // libdw sign-extends the signed forms
        return true;
      case DW_OP_plus_uconst: case DW_OP_plus: case DW_OP_minus:
        return Arithmetic(o, st, why);
      case DW_OP_deref: case DW_OP_deref_size:
        return Deref(o, st, why);
      case DW_OP_fbreg:
        return PushFrameBasePlus(o, st, why);
      case DW_OP_call_frame_cfa:
        st.push_back(f_.cfa);
        return true;
      case DW_OP_stack_value: case DW_OP_implicit_value:
        return IsValue(o, st, out, done, why);
      default:
        *why = "is described by " + OpName(a) + ", which MockItNow does not evaluate";
        return false;
    }
  }

  // DW_OP_reg*: the value is the register itself, not memory it points to.
  bool InRegister(const Op& o, Located* out, bool* done, std::string* why) const {
    const std::uint8_t a = o.atom;
    unsigned r = a == DW_OP_regx ? static_cast<unsigned>(o.n1) : a - DW_OP_reg0;
    std::uint64_t v;
    if (!Reg(r, &v, why)) return false;
    *out = {Located::kRegister, v, nullptr};
    *done = true;
    return true;
  }

  // DW_OP_breg*: an address relative to a register.
  bool PushRegisterPlus(const Op& o, Stack& st, std::string* why) const {
    const std::uint8_t a = o.atom;
    unsigned r = a == DW_OP_bregx ? static_cast<unsigned>(o.n1) : a - DW_OP_breg0;
    std::uint64_t v;
    if (!Reg(r, &v, why)) return false;
    st.push_back(v + (a == DW_OP_bregx ? o.n2 : o.n1));
    return true;
  }

  // DW_OP_fbreg: an address relative to the function's frame base, itself a
  // location expression.
  bool PushFrameBasePlus(const Op& o, Stack& st, std::string* why) const {
    Located base;
    if (plan_.frame_base.empty()) {
      *why = "is relative to a frame base the function does not have";
      return false;
    }
    if (!Eval(plan_.frame_base, &base, why)) return false;
    // A frame base named by a register (DW_OP_reg6) means its value.
    st.push_back(base.value + o.n1);
    return true;
  }

  static bool Arithmetic(const Op& o, Stack& st, std::string* why) {
    if (o.atom == DW_OP_plus_uconst) {
      if (!Need(st, 1, why)) return false;
      st.back() += o.n1;
      return true;
    }
    if (!Need(st, 2, why)) return false;
    std::uint64_t b = st.back();
    st.pop_back();
    st.back() = o.atom == DW_OP_plus ? st.back() + b : st.back() - b;
    return true;
  }

  // Reads through the address on top; an unmapped one is refused, not a crash
  // in the hook.
  static bool Deref(const Op& o, Stack& st, std::string* why) {
    if (!Need(st, 1, why)) return false;
    std::size_t n = o.atom == DW_OP_deref ? 8 : static_cast<std::size_t>(o.n1);
    std::uint64_t v = 0;
    if (n > 8 || !ReadMemory(st.back(), &v, n)) {
      *why = "is behind an address that cannot be read";
      return false;
    }
    st.back() = v;
    return true;
  }

  // DW_OP_stack_value, DW_OP_implicit_value: the parameter has no storage
  // at all, only the value the expression computed or the block it holds.
  static bool IsValue(const Op& o, const Stack& st, Located* out, bool* done,
                      std::string* why) {
    if (o.atom == DW_OP_stack_value) {
      if (!Need(st, 1, why)) return false;
      *out = {Located::kValue, st.back(), nullptr};
    } else {
      *out = {Located::kBlock, 0, &o.block};
    }
    *done = true;
    return true;
  }

  const Plan& plan_;
  const CygFrame& f_;
};

// Copies `n` bytes of what `loc` designates to `to`.
bool Fetch(const Located& loc, void* to, std::size_t n, std::string* why) {
  switch (loc.kind) {
    case Located::kMemory:
      if (ReadMemory(loc.value, to, n)) return true;
      *why = "is at an address that cannot be read";
      return false;
    case Located::kRegister:
    case Located::kValue:
      if (n > sizeof loc.value) {
        *why = "is larger than the register DWARF places it in";
        return false;
      }
      std::memcpy(to, &loc.value, n);
      return true;
    case Located::kBlock:
      if (n > loc.block->size()) {
        *why = "has a shorter implicit value than its type";
        return false;
      }
      std::memcpy(to, loc.block->data(), n);
      return true;
  }
  return false;
}

}  // namespace

namespace {

using namespace cyg_dwarf;

// The bytes of parameter `p`, piece by piece, into `to` (its size).
bool ReadPieces(const Evaluator& ev, const Param& p, unsigned char* to, std::string* problem) {
  std::size_t at = 0;
  for (const Piece& piece : p.pieces) {
    std::size_t size = piece.size ? piece.size : p.spec.size - at;
    if (at + size > p.spec.size) {
      *problem = "has more pieces in the debug information than bytes in its type";
      return false;
    }
    if (piece.expr.empty()) {  // an optimised-out piece
      *problem = "is partly optimised out at the hook";
      return false;
    }
    Located loc;
    if (!ev.Eval(piece.expr, &loc, problem) || !Fetch(loc, to + at, size, problem))
      return false;
    at += size;
  }
  if (at < p.spec.size) {  // the pieces DWARF gives end early
    *problem = "is partly optimised out at the hook (DWARF describes " + std::to_string(at) +
               " of its " + std::to_string(p.spec.size) + " bytes)";
    return false;
  }
  return true;
}

// Parameter i's object: its address into out->ptr[i], its bytes (a value)
// into out->bytes.
bool ReadParam(const Evaluator& ev, const Param& p, std::size_t i, ArgsCall* out,
               std::string* problem) {
  if (p.spec.kind == ArgSpec::kIndirect) {
    Located loc;
    if (!ev.Eval(p.pieces[0].expr, &loc, problem)) return false;
    if (loc.kind != Located::kMemory) {
      *problem = "is passed by invisible reference but not described as memory";
      return false;
    }
    out->ptr[i] = reinterpret_cast<void*>(static_cast<std::uintptr_t>(loc.value));
    return true;
  }
  unsigned char scratch[ArgsCall::kMaxBytes];
  unsigned char* to = p.spec.kind == ArgSpec::kValue ? out->bytes + p.offset : scratch;
  if (!ReadPieces(ev, p, to, problem)) return false;
  if (p.spec.kind == ArgSpec::kReference) {
    void* target;
    std::memcpy(&target, scratch, sizeof target);
    out->ptr[i] = target;
  } else {
    out->ptr[i] = to;
  }
  return true;
}

}  // namespace

bool CygArgsRead(const void* opaque, const CygFrame& frame, ArgsCall* out,
                 std::string* why) {
  const Plan& plan = *static_cast<const Plan*>(opaque);
  if (frame.pc != plan.ra) {
    *why = "the hook ran from another place than the one the debug information was read for";
    return false;
  }
  Evaluator ev(plan, frame);
  for (std::size_t i = 0; i < plan.params.size(); ++i) {
    std::string problem;
    if (!ReadParam(ev, plan.params[i], i, out, &problem)) {
      *why = plan.params[i].label + " " + problem;
      return false;
    }
  }
  return true;
}

}  // namespace internal
}  // namespace MockItNow
