// x86-64 argument reading for the instrument-functions backend: by the time
// __cyg_profile_func_enter runs, the prologue has moved the argument
// registers, and the hook call has clobbered the caller-saved ones. The
// compiler's DWARF location descriptions (libdw) say where each parameter
// lives at the hook's return address: a callee-saved register, a stack slot
// (frame base / CFA relative), the caller's stack (arguments 7+), or pieces
// of those. Anything else (a caller-saved register, DW_OP_entry_value, no
// location at all) is reported, never guessed.
#include <elfutils/libdw.h>
#include <elfutils/libdwfl.h>
#include <dwarf.h>
#include <sys/uio.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <vector>

#include "platform/x86/cyg-dwarf.h"

namespace MockItNow {
namespace internal {
namespace {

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

Dwfl* TheDwfl(bool refresh, std::string* why) {
  static const Dwfl_Callbacks kCallbacks = {dwfl_linux_proc_find_elf,
                                            dwfl_standard_find_debuginfo, nullptr,
                                            nullptr};
  static Dwfl* dwfl = nullptr;
  static bool reported = false;
  if (!dwfl) dwfl = dwfl_begin(&kCallbacks);
  if (!dwfl) {
    *why = std::string("libdw cannot start: ") + dwfl_errmsg(-1);
    return nullptr;
  }
  if (!reported || refresh) {  // again after a dlopen
    dwfl_report_begin(dwfl);
    if (dwfl_linux_proc_report(dwfl, getpid()) != 0 ||
        dwfl_report_end(dwfl, nullptr, nullptr) != 0) {
      *why = std::string("libdw cannot read this process's modules: ") + dwfl_errmsg(-1);
      return nullptr;
    }
    reported = true;
  }
  return dwfl;
}

bool IsClang(const std::string& producer) {
  return producer.find("clang") != std::string::npos;
}

// clang -O0 spills the argument registers into temporaries before the hook
// and copies them into the slots its DWARF names only after it: the slots
// hold garbage at the hook. Its producer string carries the optimisation
// level only with -grecord-command-line (mockitnow_instrument adds it).
std::string RefuseProducer(const std::string& producer) {
  if (!IsClang(producer)) return {};
  std::size_t dash = producer.find(" -");
  if (dash == std::string::npos) {
    return "its debug information comes from clang without the command line "
           "(DW_AT_producer \"" + producer + "\"), so MockItNow cannot tell whether it "
           "was optimised, and clang -O0 places the arguments where DWARF says only "
           "after the hook; compile it with -grecord-command-line (mockitnow_instrument() "
           "adds it)";
  }
  std::string level = "0";
  for (std::size_t p = producer.find(" -O", dash); p != std::string::npos;
       p = producer.find(" -O", p + 3)) {
    std::size_t end = producer.find(' ', p + 1);
    level = producer.substr(p + 3, end == std::string::npos ? std::string::npos : end - p - 3);
  }
  if (level == "0" || level.empty()) {
    return "it was compiled by clang without optimisation (-O0), whose code stores the "
           "arguments where its debug information says only after the hook has run; "
           "compile it with -O1 or more (or gcc), or use MOCKITNOW_BACKEND=fentry";
  }
  return {};
}

std::string DieName(Dwarf_Die* die) {
  const char* n = dwarf_diename(die);
  return n ? n : "";
}

std::vector<Dwarf_Die> FormalParameters(Dwarf_Die* fn) {
  std::vector<Dwarf_Die> out;
  Dwarf_Die child;
  if (dwarf_child(fn, &child) != 0) return out;
  do {
    if (dwarf_tag(&child) == DW_TAG_formal_parameter) out.push_back(child);
  } while (dwarf_siblingof(&child, &child) == 0);
  return out;
}

// The subprogram DIE whose entry is `pc`. Searched by hand: libdw 0.188's
// dwarf_getscopes finds nothing in clang 14's DWARF 5 units. Definitions sit
// at the unit's top level or inside namespaces (clang), never in functions.
bool FindFunction(Dwarf_Die* parent, Dwarf_Addr pc, Dwarf_Die* out) {
  Dwarf_Die c;
  if (dwarf_child(parent, &c) != 0) return false;
  do {
    int tag = dwarf_tag(&c);
    Dwarf_Addr entry = 0;
    if (tag == DW_TAG_subprogram) {
      if (dwarf_entrypc(&c, &entry) == 0 && entry == pc) {
        *out = c;
        return true;
      }
    } else if (tag == DW_TAG_namespace || tag == DW_TAG_class_type ||
               tag == DW_TAG_structure_type || tag == DW_TAG_union_type) {
      if (FindFunction(&c, pc, out)) return true;
    }
  } while (dwarf_siblingof(&c, &c) == 0);
  return false;
}

bool Ref(Dwarf_Die* die, unsigned name, Dwarf_Die* out) {
  Dwarf_Attribute a;
  return dwarf_attr(die, name, &a) && dwarf_formref_die(&a, out);
}

// An operation the evaluator below knows; false: the location cannot be read.
bool Supported(std::uint8_t op) {
  if (op >= DW_OP_lit0 && op <= DW_OP_lit31) return true;
  if (op >= DW_OP_reg0 && op <= DW_OP_reg31) return true;
  if (op >= DW_OP_breg0 && op <= DW_OP_breg31) return true;
  switch (op) {
    case DW_OP_addr: case DW_OP_const1u: case DW_OP_const1s: case DW_OP_const2u:
    case DW_OP_const2s: case DW_OP_const4u: case DW_OP_const4s: case DW_OP_const8u:
    case DW_OP_const8s: case DW_OP_constu: case DW_OP_consts: case DW_OP_plus_uconst:
    case DW_OP_plus: case DW_OP_minus: case DW_OP_deref: case DW_OP_deref_size:
    case DW_OP_regx: case DW_OP_bregx: case DW_OP_fbreg: case DW_OP_call_frame_cfa:
    case DW_OP_piece: case DW_OP_stack_value: case DW_OP_implicit_value:
      return true;
    default:
      return false;
  }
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

// Reads the location expression of `attr` at `pc` into pieces.
bool LocationAt(Dwarf_Attribute* attr, Dwarf_Addr pc, std::vector<Piece>* pieces,
                std::string* why) {
  Dwarf_Op* ops = nullptr;
  std::size_t len = 0;
  int n = dwarf_getlocation_addr(attr, pc, &ops, &len, 1);
  if (n < 0) {
    *why = std::string("its DWARF location cannot be read (") + dwarf_errmsg(-1) + ")";
    return false;
  }
  if (n == 0 || len == 0) {
    *why = "has no location at the hook (optimised out there)";
    return false;
  }
  Piece cur;
  for (std::size_t i = 0; i < len; ++i) {
    const Dwarf_Op& o = ops[i];
    if (!Supported(o.atom)) {
      *why = "is described by " + OpName(o.atom) + ", which MockItNow does not evaluate";
      return false;
    }
    if (o.atom == DW_OP_piece) {
      cur.size = o.number;
      pieces->push_back(std::move(cur));
      cur = Piece();
      continue;
    }
    Op op{o.atom, o.number, o.number2, {}};
    if (o.atom == DW_OP_implicit_value) {
      Dwarf_Block block;
      if (dwarf_getlocation_implicit_value(attr, &o, &block) != 0) {
        *why = "has an implicit value libdw cannot read";
        return false;
      }
      op.block.assign(block.data, block.data + block.length);
    }
    cur.expr.push_back(std::move(op));
  }
  if (!cur.expr.empty() || pieces->empty()) pieces->push_back(std::move(cur));
  return true;
}

std::string CheckType(Dwarf_Die* param, const ArgSpec& spec) {
  Dwarf_Attribute a;
  Dwarf_Die type;
  if (!dwarf_attr_integrate(param, DW_AT_type, &a) || !dwarf_formref_die(&a, &type))
    return "has no type in the debug information";
  Dwarf_Die peeled;
  if (dwarf_peel_type(&type, &peeled) == 0) type = peeled;
  int tag = dwarf_tag(&type);
  bool ref = tag == DW_TAG_reference_type || tag == DW_TAG_rvalue_reference_type;
  if ((spec.kind == ArgSpec::kReference) != ref)
    return ref ? "is a reference in the debug information but not in the registered type"
               : "is a reference in the registered type but not in the debug information";
  if (ref || tag == DW_TAG_pointer_type) {
    if (spec.size != sizeof(void*))
      return "is a pointer in the debug information, not in the registered type";
    return {};
  }
  Dwarf_Word size = 0;
  if (dwarf_aggregate_size(&type, &size) == 0 && size != spec.size) {
    return "has " + std::to_string(size) + " bytes in the debug information but " +
           std::to_string(spec.size) + " in the registered type";
  }
  Dwarf_Attribute cc;
  Dwarf_Word conv = 0;
  if (dwarf_attr(&type, DW_AT_calling_convention, &cc) && dwarf_formudata(&cc, &conv) == 0) {
    if (conv == DW_CC_pass_by_reference && spec.kind != ArgSpec::kIndirect)
      return "is passed by invisible reference, which MockItNow did not expect for its type";
    if (conv == DW_CC_pass_by_value && spec.kind == ArgSpec::kIndirect)
      return "is passed by value, which MockItNow did not expect for its type";
  }
  return {};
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
    std::vector<std::uint64_t> st;
    auto need = [&](std::size_t k) {
      if (st.size() >= k) return true;
      *why = "has a malformed DWARF location (stack underflow)";
      return false;
    };
    for (const Op& o : e) {
      std::uint8_t a = o.atom;
      if (a >= DW_OP_lit0 && a <= DW_OP_lit31) {
        st.push_back(a - DW_OP_lit0);
      } else if ((a >= DW_OP_reg0 && a <= DW_OP_reg31) || a == DW_OP_regx) {
        unsigned r = a == DW_OP_regx ? static_cast<unsigned>(o.n1) : a - DW_OP_reg0;
        std::uint64_t v;
        if (!Reg(r, &v, why)) return false;
        *out = {Located::kRegister, v, nullptr};
        return true;
      } else if ((a >= DW_OP_breg0 && a <= DW_OP_breg31) || a == DW_OP_bregx) {
        unsigned r = a == DW_OP_bregx ? static_cast<unsigned>(o.n1) : a - DW_OP_breg0;
        std::uint64_t v;
        if (!Reg(r, &v, why)) return false;
        st.push_back(v + (a == DW_OP_bregx ? o.n2 : o.n1));
      } else {
        switch (a) {
          case DW_OP_addr: case DW_OP_const1u: case DW_OP_const1s: case DW_OP_const2u:
          case DW_OP_const2s: case DW_OP_const4u: case DW_OP_const4s: case DW_OP_const8u:
          case DW_OP_const8s: case DW_OP_constu: case DW_OP_consts:
            st.push_back(o.n1);  // libdw sign-extends the signed forms
            break;
          case DW_OP_plus_uconst:
            if (!need(1)) return false;
            st.back() += o.n1;
            break;
          case DW_OP_plus: case DW_OP_minus: {
            if (!need(2)) return false;
            std::uint64_t b = st.back();
            st.pop_back();
            st.back() = a == DW_OP_plus ? st.back() + b : st.back() - b;
            break;
          }
          case DW_OP_deref: case DW_OP_deref_size: {
            if (!need(1)) return false;
            std::size_t n = a == DW_OP_deref ? 8 : static_cast<std::size_t>(o.n1);
            std::uint64_t v = 0;
            if (n > 8 || !ReadMemory(st.back(), &v, n)) {
              *why = "is behind an address that cannot be read";
              return false;
            }
            st.back() = v;
            break;
          }
          case DW_OP_fbreg: {
            Located base;
            if (plan_.frame_base.empty()) {
              *why = "is relative to a frame base the function does not have";
              return false;
            }
            if (!Eval(plan_.frame_base, &base, why)) return false;
            // A frame base named by a register (DW_OP_reg6) means its value.
            st.push_back(base.value + o.n1);
            break;
          }
          case DW_OP_call_frame_cfa:
            st.push_back(f_.cfa);
            break;
          case DW_OP_stack_value:
            if (!need(1)) return false;
            *out = {Located::kValue, st.back(), nullptr};
            return true;
          case DW_OP_implicit_value:
            *out = {Located::kBlock, 0, &o.block};
            return true;
          default:
            *why = "is described by " + OpName(a) + ", which MockItNow does not evaluate";
            return false;
        }
      }
    }
    if (!need(1)) return false;
    *out = {Located::kMemory, st.back(), nullptr};
    return true;
  }

 private:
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

std::shared_ptr<const void> CygArgsPlan(const unsigned char* entry,
                                        const unsigned char* hook_ra,
                                        const ArgSpec* specs, std::size_t n, bool member,
                                        std::string* why) {
  static std::mutex mutex;  // libdw's Dwfl is not thread-safe
  std::lock_guard<std::mutex> lock(mutex);
  const Dwarf_Addr addr = reinterpret_cast<std::uintptr_t>(entry);
  Dwfl* dwfl = TheDwfl(false, why);
  if (!dwfl) return nullptr;
  Dwfl_Module* mod = dwfl_addrmodule(dwfl, addr);
  if (!mod) {
    dwfl = TheDwfl(true, why);
    if (!dwfl) return nullptr;
    mod = dwfl_addrmodule(dwfl, addr);
  }
  Dwarf_Addr bias = 0;
  Dwarf_Die* cu = mod ? dwfl_module_addrdie(mod, addr, &bias) : nullptr;
  // Without .debug_aranges (clang's default) libdw finds no unit by address:
  // ask each unit whether it covers the entry.
  for (Dwarf_Die* u = nullptr; !cu && mod && (u = dwfl_module_nextcu(mod, u, &bias));) {
    if (dwarf_haspc(u, addr - bias) > 0) cu = u;
  }
  if (!cu) {
    *why = "no debug information (DWARF) covers its code; compile the code under test "
           "with -g (mockitnow_instrument() adds it)";
    return nullptr;
  }
  Dwarf_Attribute pa;
  const char* producer_c = dwarf_formstring(dwarf_attr(cu, DW_AT_producer, &pa));
  std::string refused = RefuseProducer(producer_c ? producer_c : "");
  if (!refused.empty()) {
    *why = refused;
    return nullptr;
  }
  const Dwarf_Addr pc = addr - bias;
  Dwarf_Die fn;
  if (!FindFunction(cu, pc, &fn)) {
    *why = "no debug information (DWARF) describes a function starting at its entry; "
           "compile the code under test with -g (mockitnow_instrument() adds it)";
    return nullptr;
  }
  auto plan = std::make_shared<Plan>();
  plan->ra = reinterpret_cast<std::uintptr_t>(hook_ra);
  const Dwarf_Addr ra = plan->ra - bias;

  std::vector<Dwarf_Die> concrete = FormalParameters(&fn);
  std::vector<Dwarf_Die> declared = concrete;  // the order of the parameters
  Dwarf_Die origin;
  const bool has_origin = Ref(&fn, DW_AT_abstract_origin, &origin);
  if (has_origin) declared = FormalParameters(&origin);
  if (declared.size() != n) {
    *why = "its debug information lists " + std::to_string(declared.size()) +
           " parameters (`this` included) where its type has " + std::to_string(n);
    return nullptr;
  }
  Dwarf_Attribute fb;
  if (dwarf_attr_integrate(&fn, DW_AT_frame_base, &fb)) {
    std::vector<Piece> base;
    std::string fb_why;
    if (LocationAt(&fb, ra, &base, &fb_why) && base.size() == 1) plan->frame_base = base[0].expr;
  }
  std::size_t offset = 0;
  for (std::size_t i = 0; i < n; ++i) {
    Param p;
    p.spec = specs[i];
    std::string name = DieName(&declared[i]);
    if (member && i == 0) {
      p.label = "the object (this)";
    } else {
      p.label = "argument " + std::to_string(i - (member ? 1 : 0)) +
                (name.empty() ? "" : " (`" + name + "`)");
    }
    Dwarf_Die* located = nullptr;
    if (!has_origin) {
      located = &concrete[i];
    } else {
      for (Dwarf_Die& c : concrete) {
        Dwarf_Die o;
        if (Ref(&c, DW_AT_abstract_origin, &o) &&
            dwarf_dieoffset(&o) == dwarf_dieoffset(&declared[i])) {
          located = &c;
          break;
        }
      }
    }
    std::string problem = CheckType(&declared[i], p.spec);
    Dwarf_Attribute loc;
    if (problem.empty()) {
      if (!located || !dwarf_attr(located, DW_AT_location, &loc))
        problem = "has no location in the debug information (optimised out)";
      else
        LocationAt(&loc, ra, &p.pieces, &problem);
    }
    if (problem.empty() && p.pieces.back().size != 0) {
      std::size_t described = 0;
      for (const Piece& piece : p.pieces) described += piece.size;
      if (described < p.spec.size)
        problem = "is partly optimised out at the hook (DWARF describes " +
                  std::to_string(described) + " of its " + std::to_string(p.spec.size) +
                  " bytes)";
    }
    if (problem.empty() && p.spec.kind == ArgSpec::kIndirect &&
        (p.pieces.size() != 1 || p.pieces[0].size != 0)) {
      problem = "is passed by invisible reference but described in pieces";
    }
    if (!problem.empty()) {
      *why = p.label + " " + problem;
      return nullptr;
    }
    if (p.spec.kind == ArgSpec::kValue) {
      offset = (offset + p.spec.align - 1) / p.spec.align * p.spec.align;
      p.offset = offset;
      offset += p.spec.size;
    }
    plan->params.push_back(std::move(p));
  }
  if (n > ArgsCall::kMaxArgs || offset > ArgsCall::kMaxBytes) {
    *why = "its arguments exceed what the hook can carry (" +
           std::to_string(ArgsCall::kMaxArgs) + " arguments, " +
           std::to_string(ArgsCall::kMaxBytes) + " bytes of values)";
    return nullptr;
  }
  return plan;
}

bool CygArgsRead(const void* opaque, const CygFrame& frame, ArgsCall* out,
                 std::string* why) {
  const Plan& plan = *static_cast<const Plan*>(opaque);
  if (frame.pc != plan.ra) {
    *why = "the hook ran from another place than the one the debug information was read for";
    return false;
  }
  Evaluator ev(plan, frame);
  for (std::size_t i = 0; i < plan.params.size(); ++i) {
    const Param& p = plan.params[i];
    std::string problem;
    bool ok = true;
    if (p.spec.kind == ArgSpec::kIndirect) {
      Located loc;
      ok = ev.Eval(p.pieces[0].expr, &loc, &problem);
      if (ok && loc.kind != Located::kMemory) {
        ok = false;
        problem = "is passed by invisible reference but not described as memory";
      }
      if (ok) out->ptr[i] = reinterpret_cast<void*>(static_cast<std::uintptr_t>(loc.value));
    } else {
      unsigned char scratch[ArgsCall::kMaxBytes];
      unsigned char* to = p.spec.kind == ArgSpec::kValue ? out->bytes + p.offset : scratch;
      std::size_t at = 0;
      for (const Piece& piece : p.pieces) {
        std::size_t size = piece.size ? piece.size : p.spec.size - at;
        if (at + size > p.spec.size) {
          ok = false;
          problem = "has more pieces in the debug information than bytes in its type";
          break;
        }
        Located loc;
        if (piece.expr.empty()) {  // an optimised-out piece
          ok = false;
          problem = "is partly optimised out at the hook";
          break;
        }
        if (!ev.Eval(piece.expr, &loc, &problem) || !Fetch(loc, to + at, size, &problem)) {
          ok = false;
          break;
        }
        at += size;
      }
      if (ok && at < p.spec.size) {  // the pieces DWARF gives end early
        ok = false;
        problem = "is partly optimised out at the hook (DWARF describes " +
                  std::to_string(at) + " of its " + std::to_string(p.spec.size) + " bytes)";
      }
      if (ok && p.spec.kind == ArgSpec::kReference) {
        void* target;
        std::memcpy(&target, scratch, sizeof target);
        out->ptr[i] = target;
      } else if (ok) {
        out->ptr[i] = to;
      }
    }
    if (!ok) {
      *why = p.label + " " + problem;
      return false;
    }
  }
  return true;
}

}  // namespace internal
}  // namespace MockItNow
