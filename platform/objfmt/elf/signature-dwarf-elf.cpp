// A registered function's signature as its module's DWARF (libdw) states
// it: the return and parameter types, which of the parameters the compiler
// put in registers, whether it is variadic. REGISTER_SYMBOL has no C++
// type to go by for a function found by name; the debug information is
// what its declared signature is checked against.
#include <dwarf.h>
#include <elfutils/libdw.h>

#include <cstddef>
#include <cstdint>
#include <mutex>
#include <string>

#include "MockItNow/internal/platform.h"
#include "platform/objfmt/elf/dwarf-index-elf.h"

namespace MockItNow {
namespace internal {
namespace {

using namespace dwarf_index;

// The type DIE `owner` names (its DW_AT_type); false for none: void.
bool TypeOf(Dwarf_Die* owner, Dwarf_Die* type) {
  Dwarf_Attribute a;
  return dwarf_attr_integrate(owner, DW_AT_type, &a) && dwarf_formref_die(&a, type);
}

// A type as the demangler would write it ("char const*"), and its kind and
// size with typedefs and cv-qualifiers looked through.
std::string TypeName(Dwarf_Die* type, int depth);
std::string InnerName(Dwarf_Die* type, int depth) {
  Dwarf_Die inner;
  if (!TypeOf(type, &inner)) return "void";
  return TypeName(&inner, depth + 1);
}
std::string TypeName(Dwarf_Die* type, int depth) {
  if (depth > 16) return "?";
  switch (dwarf_tag(type)) {
    case DW_TAG_const_type: return InnerName(type, depth) + " const";
    case DW_TAG_volatile_type: return InnerName(type, depth) + " volatile";
    case DW_TAG_restrict_type: return InnerName(type, depth);
    case DW_TAG_pointer_type: return InnerName(type, depth) + "*";
    case DW_TAG_reference_type: return InnerName(type, depth) + "&";
    case DW_TAG_rvalue_reference_type: return InnerName(type, depth) + "&&";
    default: {
      const char* name = dwarf_diename(type);
      return name ? name : "?";
    }
  }
}

// Typedefs and qualifiers change neither how a value is passed nor its
// size, so the kind is the type's under them. False where there is none:
// `const void` (only ever behind a pointer), or a chain too long to be real.
bool Unqualified(Dwarf_Die* type) {
  for (int hops = 0; hops < 16; ++hops) {
    switch (dwarf_tag(type)) {
      case DW_TAG_typedef:
      case DW_TAG_const_type:
      case DW_TAG_volatile_type:
      case DW_TAG_restrict_type:
      case DW_TAG_atomic_type: {
        Dwarf_Die inner;
        if (!TypeOf(type, &inner)) return false;
        *type = inner;
        break;
      }
      default:
        return true;
    }
  }
  return false;
}

bool IsFloating(Dwarf_Die* base_type) {
  Dwarf_Attribute a;
  Dwarf_Word encoding = 0;
  return dwarf_attr(base_type, DW_AT_encoding, &a) && dwarf_formudata(&a, &encoding) == 0 &&
         (encoding == DW_ATE_float || encoding == DW_ATE_complex_float);
}

// What the signature check compares: how a value of the type is passed.
DebugType::Kind KindOf(Dwarf_Die* type) {
  switch (dwarf_tag(type)) {
    case DW_TAG_pointer_type:
    case DW_TAG_ptr_to_member_type:
      return DebugType::kPointer;
    case DW_TAG_reference_type:
    case DW_TAG_rvalue_reference_type:
      return DebugType::kReference;
    case DW_TAG_base_type:
      return IsFloating(type) ? DebugType::kFloat : DebugType::kInteger;
    case DW_TAG_enumeration_type:
      return DebugType::kInteger;
    case DW_TAG_structure_type:
    case DW_TAG_class_type:
    case DW_TAG_union_type:
      return DebugType::kClass;
    default:
      return DebugType::kOther;
  }
}

DebugType DescribeType(Dwarf_Die* owner) {
  DebugType t;
  Dwarf_Die type;
  if (!TypeOf(owner, &type)) return t;  // no type: void
  t.name = TypeName(&type, 0);
  uint8_t address_size = sizeof(void*);
  Dwarf_Die cu;
  dwarf_diecu(&type, &cu, &address_size, nullptr);
  if (!Unqualified(&type)) return t;  // void
  t.kind = KindOf(&type);
  // A reference is passed as an address whatever it refers to; a pointer
  // type's DIE may leave its size out.
  if (t.kind == DebugType::kReference) {
    t.size = address_size;
    return t;
  }
  const int size = dwarf_bytesize(&type);
  t.size = size > 0 ? static_cast<std::size_t>(size)
                    : (t.kind == DebugType::kPointer ? address_size : 0);
  return t;
}

// Whether the parameter is in a register when the function starts (only
// the definition itself has locations): DW_OP_reg* names one.
bool InRegisterAtEntry(Dwarf_Die* param, Dwarf_Addr entry) {
  Dwarf_Attribute a;
  Dwarf_Op* ops = nullptr;
  std::size_t nops = 0;
  return dwarf_attr(param, DW_AT_location, &a) &&
         dwarf_getlocation_addr(&a, entry, &ops, &nops, 1) == 1 && nops > 0 &&
         ((ops[0].atom >= DW_OP_reg0 && ops[0].atom <= DW_OP_reg31) ||
          ops[0].atom == DW_OP_regx);
}

// The parameters `holder` lists (artificial ones such as `this` left out),
// each one's type found through its abstract origin; false when it lists
// none and the function is not variadic either.
bool ReadParams(Dwarf_Die* holder, Dwarf_Addr entry, DebugFunction* out) {
  out->params.clear();
  out->variadic = false;
  out->first_register_param = -1;
  Dwarf_Die c;
  if (dwarf_child(holder, &c) != 0) return false;
  do {
    if (dwarf_tag(&c) == DW_TAG_unspecified_parameters) out->variadic = true;
    if (dwarf_tag(&c) != DW_TAG_formal_parameter) continue;
    Dwarf_Attribute a;
    bool artificial = false;
    if (dwarf_attr_integrate(&c, DW_AT_artificial, &a)) dwarf_formflag(&a, &artificial);
    if (artificial) continue;
    if (out->first_register_param < 0 && InRegisterAtEntry(&c, entry))
      out->first_register_param = static_cast<int>(out->params.size());
    out->params.push_back(DescribeType(&c));
  } while (dwarf_siblingof(&c, &c) == 0);
  return !out->params.empty() || out->variadic;
}

// Where a function's parameters may be listed besides its definition: its
// declaration (a member defined out of its class), through its origin.
Dwarf_Die Declaration(Dwarf_Die definition) {
  Dwarf_Die origin = Origin(definition), spec;
  Dwarf_Attribute a;
  if (dwarf_attr(&origin, DW_AT_specification, &a) && dwarf_formref_die(&a, &spec))
    return spec;
  return origin;
}

}  // namespace

void DescribeFunction(const void* entry, DebugFunction* out) {
  *out = DebugFunction();
  std::lock_guard<std::mutex> lock(g_mutex);
  std::string module;
  ModuleIndex* index = ModuleOf(entry, &module, &out->why);
  if (!index) return;
  if (!index->dwarf) {
    out->why = module + " has no debug information";
    return;
  }
  auto fn = index->entries.find(reinterpret_cast<Dwarf_Addr>(entry) - index->bias);
  Dwarf_Die die;
  if (fn == index->entries.end() || !dwarf_offdie(index->dwarf, fn->second.die, &die)) {
    out->why = "its translation unit in " + module + " has no debug information";
    return;
  }
  out->found = true;
  out->file = SourceFile(&die);
  out->ret = DescribeType(&die);
  Dwarf_Attribute a;
  Dwarf_Word cc = 0;
  out->call_changed = dwarf_attr_integrate(&die, DW_AT_calling_convention, &a) &&
                      dwarf_formudata(&a, &cc) == 0 && cc == DW_CC_nocall;
  // The definition's parameters, else (some compilers list none there for
  // a member defined out of its class) its declaration's.
  Dwarf_Die holders[2] = {die, Declaration(die)};
  for (Dwarf_Die& holder : holders)
    if (ReadParams(&holder, fn->first, out)) break;
}

}  // namespace internal
}  // namespace MockItNow
