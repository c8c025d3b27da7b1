// x86-64 argument reading for the instrument-functions backend, at
// registration: the plan of where each parameter is. By the time
// __cyg_profile_func_enter runs, the prologue has moved the argument
// registers, and the hook call has clobbered the caller-saved ones. The
// compiler's DWARF location descriptions (libdw) say where each parameter
// lives at the hook's return address: a callee-saved register, a stack slot
// (frame base / CFA relative), the caller's stack (arguments 7+), or pieces
// of those. Anything else (a caller-saved register, DW_OP_entry_value, no
// location at all) is reported, never guessed. The hook's half, which
// evaluates the plan in each call, is cyg-dwarf-eval-x86_64-sysv.cpp.
#include <elfutils/libdw.h>
#include <elfutils/libdwfl.h>
#include <dwarf.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <mutex>
#include <vector>

#include "platform/abi/x86_64-sysv/cyg-dwarf-plan-x86_64-sysv.h"

namespace MockItNow {
namespace internal {
namespace {

using namespace cyg_dwarf;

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

// The compilation unit whose code holds `addr`, and its module's bias.
Dwarf_Die* UnitOf(Dwarf_Addr addr, Dwarf_Addr* bias, std::string* why) {
  Dwfl* dwfl = TheDwfl(false, why);
  if (!dwfl) return nullptr;
  Dwfl_Module* mod = dwfl_addrmodule(dwfl, addr);
  if (!mod) {
    dwfl = TheDwfl(true, why);
    if (!dwfl) return nullptr;
    mod = dwfl_addrmodule(dwfl, addr);
  }
  Dwarf_Die* cu = mod ? dwfl_module_addrdie(mod, addr, bias) : nullptr;
  // Without .debug_aranges (clang's default) libdw finds no unit by address:
  // ask each unit whether it covers the entry.
  for (Dwarf_Die* u = nullptr; !cu && mod && (u = dwfl_module_nextcu(mod, u, bias));) {
    if (dwarf_haspc(u, addr - *bias) > 0) cu = u;
  }
  if (!cu) {
    *why = "no debug information (DWARF) covers its code; compile the code under test "
           "with -g (mockitnow_instrument() adds it)";
  }
  return cu;
}

// The concrete (inlined or out-of-line) DIE of declared parameter `d`: the
// one whose abstract origin it is, or the same position without an origin.
Dwarf_Die* ConcreteOf(std::vector<Dwarf_Die>& concrete, bool has_origin, Dwarf_Die* d,
                      std::size_t i) {
  if (!has_origin) return &concrete[i];
  for (Dwarf_Die& c : concrete) {
    Dwarf_Die o;
    if (Ref(&c, DW_AT_abstract_origin, &o) && dwarf_dieoffset(&o) == dwarf_dieoffset(d))
      return &c;
  }
  return nullptr;
}

// Where parameter `p` is at the hook (return address `ra`): empty, or why
// it cannot be read.
std::string LocateParam(Param* p, Dwarf_Die* declared, Dwarf_Die* located, Dwarf_Addr ra) {
  std::string problem = CheckType(declared, p->spec);
  if (!problem.empty()) return problem;
  Dwarf_Attribute loc;
  if (!located || !dwarf_attr(located, DW_AT_location, &loc))
    return "has no location in the debug information (optimised out)";
  if (!LocationAt(&loc, ra, &p->pieces, &problem)) return problem;
  if (p->pieces.back().size != 0) {
    std::size_t described = 0;
    for (const Piece& piece : p->pieces) described += piece.size;
    if (described < p->spec.size)
      return "is partly optimised out at the hook (DWARF describes " +
             std::to_string(described) + " of its " + std::to_string(p->spec.size) +
             " bytes)";
  }
  if (p->spec.kind == ArgSpec::kIndirect &&
      (p->pieces.size() != 1 || p->pieces[0].size != 0))
    return "is passed by invisible reference but described in pieces";
  return problem;
}

// Each parameter's label, location pieces and place in ArgsCall::bytes.
bool PlanParams(Plan* plan, std::vector<Dwarf_Die>& declared,
                std::vector<Dwarf_Die>& concrete, bool has_origin, const ArgSpec* specs,
                bool member, Dwarf_Addr ra, std::string* why) {
  const std::size_t n = declared.size();
  std::size_t offset = 0;
  for (std::size_t i = 0; i < n; ++i) {
    Param p;
    p.spec = specs[i];
    const std::string name = DieName(&declared[i]);
    p.label = member && i == 0 ? std::string("the object (this)")
                               : "argument " + std::to_string(i - (member ? 1 : 0)) +
                                     (name.empty() ? "" : " (`" + name + "`)");
    const std::string problem = LocateParam(
        &p, &declared[i], ConcreteOf(concrete, has_origin, &declared[i], i), ra);
    if (!problem.empty()) {
      *why = p.label + " " + problem;
      return false;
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
    return false;
  }
  return true;
}

}  // namespace

std::shared_ptr<const void> CygArgsPlan(const unsigned char* entry,
                                        const unsigned char* hook_ra,
                                        const ArgSpec* specs, std::size_t n, bool member,
                                        std::string* why) {
  static std::mutex mutex;  // libdw's Dwfl is not thread-safe
  std::lock_guard<std::mutex> lock(mutex);
  const Dwarf_Addr addr = reinterpret_cast<std::uintptr_t>(entry);
  Dwarf_Addr bias = 0;
  Dwarf_Die* cu = UnitOf(addr, &bias, why);
  if (!cu) return nullptr;
  Dwarf_Attribute pa;
  const char* producer_c = dwarf_formstring(dwarf_attr(cu, DW_AT_producer, &pa));
  std::string refused = RefuseProducer(producer_c ? producer_c : "");
  if (!refused.empty()) {
    *why = refused;
    return nullptr;
  }
  Dwarf_Die fn;
  if (!FindFunction(cu, addr - bias, &fn)) {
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
  if (!PlanParams(plan.get(), declared, concrete, has_origin, specs, member, ra, why))
    return nullptr;
  return plan;
}

}  // namespace internal
}  // namespace MockItNow
