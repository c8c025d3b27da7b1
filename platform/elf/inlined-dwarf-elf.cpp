// Where a registered function was inlined, from the DWARF of the loaded
// modules (libdw): a call the compiler inlined never reaches the hook, so a
// mock is silently bypassed there unless registration says so.
//
// Each module with debug information is indexed once per process: the entry
// of every out-of-line function (to find the registered one), and every
// inlined copy (DW_TAG_inlined_subroutine with code) by the function it is a
// copy of. A copy names its function through DW_AT_abstract_origin, which
// gcc and clang point at the function's abstract DIE in the same unit; the
// out-of-line definition points there too (or is that DIE itself when
// nothing in its unit inlined it). Copies in other units (an `inline`
// function of a header) have their own abstract DIE, so an external
// function's copies are also matched by linkage name, in every module.
#include <cxxabi.h>
#include <dlfcn.h>
#include <dwarf.h>
#include <elfutils/libdw.h>
#include <elfutils/libdwfl.h>
#include <link.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "MockItNow/internal/platform.h"

namespace MockItNow {
namespace internal {
namespace {

struct Site {
  Dwarf_Off inlined;  // the DW_TAG_inlined_subroutine
  Dwarf_Off caller;   // the subprogram or inlined copy it sits in
};

// Names point into libdw's string tables (the Dwarf stays open): indexing
// a -g test executable creates no string of its own.
struct Function {
  Dwarf_Off key;                   // its abstract DIE (or its own, if it has none)
  std::string_view linkage;        // external functions only: matched across units
  Dwarf_Off die;                   // the out-of-line definition itself
};

struct ModuleIndex {
  Dwfl* dwfl = nullptr;  // kept: sites are resolved to names on demand
  Dwarf* dwarf = nullptr;
  Dwarf_Addr bias = 0;
  std::unordered_map<Dwarf_Addr, Function> entries;  // DWARF address -> function
  std::vector<Site> sites;
  std::unordered_multimap<Dwarf_Off, std::size_t> by_key;
  std::unordered_multimap<std::string_view, std::size_t> by_linkage;
};

std::string_view AttrString(Dwarf_Die* die, unsigned name) {
  Dwarf_Attribute a;
  const char* s = dwarf_attr_integrate(die, name, &a) ? dwarf_formstring(&a) : nullptr;
  return s ? s : "";
}

std::string_view LinkageName(Dwarf_Die* die) {
  std::string_view s = AttrString(die, DW_AT_linkage_name);
  return s.empty() ? AttrString(die, DW_AT_MIPS_linkage_name) : s;
}

// Follows DW_AT_abstract_origin to the subprogram a concrete DIE is an
// instance of: gcc's out-of-line copy of an inline function points its own
// inlined copies at the abstract copy's children, hence the loop.
Dwarf_Die Origin(Dwarf_Die die) {
  for (int hops = 0; hops < 8; ++hops) {
    Dwarf_Attribute a;
    Dwarf_Die next;
    if (!dwarf_attr(&die, DW_AT_abstract_origin, &a) || !dwarf_formref_die(&a, &next)) break;
    die = next;
  }
  return die;
}

bool HasCode(Dwarf_Die* die) {
  return dwarf_hasattr(die, DW_AT_low_pc) || dwarf_hasattr(die, DW_AT_ranges) ||
         dwarf_hasattr(die, DW_AT_entry_pc);
}

bool EntryOf(Dwarf_Die* die, Dwarf_Addr* pc) {
  if (dwarf_entrypc(die, pc) == 0) return true;
  // gcc's hot/cold split functions have only DW_AT_ranges; the entry is
  // the first range's start.
  Dwarf_Addr base, start, end;
  return dwarf_ranges(die, 0, &base, &start, &end) > 0 && (*pc = start, true);
}

bool IsExternal(Dwarf_Die* die) {
  Dwarf_Attribute a;
  bool flag = false;
  return dwarf_attr_integrate(die, DW_AT_external, &a) && dwarf_formflag(&a, &flag) == 0 &&
         flag;
}

// Only the DIEs that can hold code are entered: namespaces, functions and
// their blocks. Types and variables, most of a unit, are stepped over.
void Walk(Dwarf_Die* parent, Dwarf_Off caller, ModuleIndex* index) {
  Dwarf_Die c;
  if (dwarf_child(parent, &c) != 0) return;
  do {
    switch (dwarf_tag(&c)) {
      case DW_TAG_subprogram: {
        if (!HasCode(&c)) break;  // a declaration or an abstract instance
        Dwarf_Addr pc;
        if (EntryOf(&c, &pc)) {
          Dwarf_Die origin = Origin(c);
          Function fn{dwarf_dieoffset(&origin), {}, dwarf_dieoffset(&c)};
          if (IsExternal(&c)) fn.linkage = LinkageName(&c);
          index->entries.emplace(pc, fn);
        }
        Walk(&c, dwarf_dieoffset(&c), index);
        break;
      }
      case DW_TAG_inlined_subroutine: {
        if (!HasCode(&c)) break;  // inside an abstract instance: no code
        Dwarf_Die origin = Origin(c);
        const std::size_t i = index->sites.size();
        index->sites.push_back({dwarf_dieoffset(&c), caller});
        index->by_key.emplace(dwarf_dieoffset(&origin), i);
        if (IsExternal(&origin)) {
          std::string_view linkage = LinkageName(&origin);
          if (!linkage.empty()) index->by_linkage.emplace(linkage, i);
        }
        Walk(&c, dwarf_dieoffset(&c), index);
        break;
      }
      case DW_TAG_namespace:
        Walk(&c, 0, index);
        break;
      case DW_TAG_lexical_block:
      case DW_TAG_try_block:
      case DW_TAG_catch_block:
        Walk(&c, caller, index);
        break;
      default:
        break;
    }
  } while (dwarf_siblingof(&c, &c) == 0);
}

// Only the module's own debug information is read. libdw's standard
// search for a separate one loads the debuginfod client (libcurl and a
// dozen libraries: 0.2 s for the first registration, and a network fetch
// where DEBUGINFOD_URLS is set) for each system library without any.
int NoSeparateDebugInfo(Dwfl_Module*, void**, const char*, Dwarf_Addr, const char*,
                        const char*, GElf_Word, char**) {
  return -1;
}

// Reads one module; `dwarf` stays null when it has no debug information.
void Index(const char* path, Dwarf_Addr load_bias, ModuleIndex* index) {
  static const Dwfl_Callbacks kCallbacks = {nullptr, NoSeparateDebugInfo, nullptr, nullptr};
  index->dwfl = dwfl_begin(&kCallbacks);
  if (!index->dwfl) return;
  dwfl_report_begin(index->dwfl);
  Dwfl_Module* mod = dwfl_report_elf(index->dwfl, path, path, -1, load_bias, true);
  dwfl_report_end(index->dwfl, nullptr, nullptr);
  if (!mod) return;
  index->dwarf = dwfl_module_getdwarf(mod, &index->bias);
  if (!index->dwarf) return;
  Dwarf_CU* cu = nullptr;
  Dwarf_Die cudie, subdie;
  uint8_t unit_type;
  while (dwarf_get_units(index->dwarf, cu, &cu, nullptr, &unit_type, &cudie, &subdie) == 0) {
    if (unit_type == DW_UT_skeleton) cudie = subdie;  // split DWARF: the real unit
    Walk(&cudie, 0, index);
  }
}

std::mutex g_mutex;
using CacheKey = std::pair<std::uintptr_t, std::string>;
std::map<CacheKey, std::unique_ptr<ModuleIndex>>& Cache() {
  static auto* cache = new std::map<CacheKey, std::unique_ptr<ModuleIndex>>;
  return *cache;
}

// The index of a loaded module, read on first use (under g_mutex).
ModuleIndex* IndexOf(const struct link_map* lm) {
  // The main program has an empty l_name: the kernel's link names it.
  const std::string path = (lm->l_name && *lm->l_name) ? lm->l_name : "/proc/self/exe";
  auto& slot = Cache()[{static_cast<std::uintptr_t>(lm->l_addr), path}];
  if (!slot) {
    slot = std::make_unique<ModuleIndex>();
    Index(path.c_str(), lm->l_addr, slot.get());
  }
  return slot.get();
}

std::string Demangled(std::string_view name) {
  const std::string mangled(name);
  int status = 0;
  char* out = abi::__cxa_demangle(mangled.c_str(), nullptr, nullptr, &status);
  if (status != 0 || !out) return mangled;
  std::string s(out);
  std::free(out);
  return s;
}

std::string FunctionName(Dwarf_Die* die) {
  std::string_view linkage = LinkageName(die);
  if (!linkage.empty()) return Demangled(linkage);
  std::string_view name = AttrString(die, DW_AT_name);
  return name.empty() ? "an unnamed function" : std::string(name);
}

InlinedCopy Describe(const ModuleIndex& index, const Site& site) {
  InlinedCopy copy;
  Dwarf_Die die, caller, cu;
  if (site.caller && dwarf_offdie(index.dwarf, site.caller, &caller))
    copy.caller = FunctionName(&caller);
  else
    copy.caller = "a function";
  if (!dwarf_offdie(index.dwarf, site.inlined, &die)) return copy;
  Dwarf_Attribute a;
  Dwarf_Word file = 0, line = 0;
  if (dwarf_attr(&die, DW_AT_call_line, &a) && dwarf_formudata(&a, &line) == 0)
    copy.line = static_cast<int>(line);
  Dwarf_Files* files = nullptr;
  std::size_t nfiles = 0;
  if (dwarf_attr(&die, DW_AT_call_file, &a) && dwarf_formudata(&a, &file) == 0 &&
      dwarf_diecu(&die, &cu, nullptr, nullptr) &&
      dwarf_getsrcfiles(&cu, &files, &nfiles) == 0 && file < nfiles) {
    if (const char* path = dwarf_filesrc(files, file, nullptr, nullptr)) {
      const char* slash = std::strrchr(path, '/');
      copy.file = slash ? slash + 1 : path;
    }
  }
  return copy;
}

std::string BaseName(const char* path) {
  if (!path) return "";
  const char* slash = std::strrchr(path, '/');
  return slash ? slash + 1 : path;
}

// The source file a function was declared in, else its unit's name.
std::string SourceFile(Dwarf_Die* die) {
  if (const char* decl = dwarf_decl_file(die)) return decl;
  Dwarf_Die cu;
  const char* unit = dwarf_diecu(die, &cu, nullptr, nullptr) ? dwarf_diename(&cu) : nullptr;
  return unit ? unit : "";
}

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

// The module of `entry` and its index (under g_mutex), or null with `why`.
ModuleIndex* ModuleOf(const void* entry, std::string* module, std::string* why) {
  Dl_info dl;
  struct link_map* home = nullptr;
  if (!dladdr1(entry, &dl, reinterpret_cast<void**>(&home), RTLD_DL_LINKMAP) || !home) {
    *why = "no loaded module contains it";
    return nullptr;
  }
  *module = (home->l_name && *home->l_name) ? home->l_name : "the executable";
  return IndexOf(home);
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
  // The parameters: the definition's, else (nothing there, as with a
  // member defined out of its class by some compilers) its declaration's;
  // each parameter's type is found through its abstract origin.
  Dwarf_Die holders[2] = {die, Origin(die)};
  Dwarf_Die spec;
  if (dwarf_attr(&holders[1], DW_AT_specification, &a) && dwarf_formref_die(&a, &spec))
    holders[1] = spec;
  for (Dwarf_Die& holder : holders) {
    Dwarf_Die c;
    out->params.clear();
    out->variadic = false;
    out->first_register_param = -1;
    if (dwarf_child(&holder, &c) == 0) {
      do {
        if (dwarf_tag(&c) == DW_TAG_unspecified_parameters) out->variadic = true;
        if (dwarf_tag(&c) != DW_TAG_formal_parameter) continue;
        bool artificial = false;
        if (dwarf_attr_integrate(&c, DW_AT_artificial, &a)) dwarf_formflag(&a, &artificial);
        if (artificial) continue;
        // Where the parameter is when the function starts (only the
        // definition itself has locations): DW_OP_reg* is a register.
        Dwarf_Op* ops = nullptr;
        std::size_t nops = 0;
        if (out->first_register_param < 0 && dwarf_attr(&c, DW_AT_location, &a) &&
            dwarf_getlocation_addr(&a, fn->first, &ops, &nops, 1) == 1 && nops > 0 &&
            ((ops[0].atom >= DW_OP_reg0 && ops[0].atom <= DW_OP_reg31) ||
             ops[0].atom == DW_OP_regx))
          out->first_register_param = static_cast<int>(out->params.size());
        out->params.push_back(DescribeType(&c));
      } while (dwarf_siblingof(&c, &c) == 0);
    }
    if (!out->params.empty() || out->variadic) break;
  }
}

std::vector<std::string> FindInlinedOnly(const std::string& name) {
  std::vector<std::string> out;
  std::lock_guard<std::mutex> lock(g_mutex);
  Dl_info dl;
  struct link_map* first = nullptr;
  if (!dladdr1(reinterpret_cast<const void*>(&FindInlinedOnly), &dl,
               reinterpret_cast<void**>(&first), RTLD_DL_LINKMAP) || !first)
    return out;
  while (first->l_prev) first = first->l_prev;
  for (struct link_map* lm = first; lm; lm = lm->l_next) {
    if (lm != first && (!lm->l_name || lm->l_name[0] != '/')) continue;  // the vdso
    ModuleIndex* index = IndexOf(lm);
    if (!index->dwarf) continue;
    std::set<Dwarf_Off> out_of_line, reported;
    for (const auto& entry : index->entries) out_of_line.insert(entry.second.key);
    for (const auto& [key, site] : index->by_key) {
      Dwarf_Die origin;
      if (out_of_line.count(key) || reported.count(key) ||
          !dwarf_offdie(index->dwarf, key, &origin))
        continue;
      const char* own = dwarf_diename(&origin);
      if (!own || name != own) continue;
      reported.insert(key);
      InlinedCopy copy = Describe(*index, index->sites[site]);
      out.push_back(std::string(own) + " (" + BaseName(SourceFile(&origin).c_str()) + "), inlined into " +
                    copy.caller + (copy.file.empty() ? "" : " at " + copy.file + ":" +
                                                                std::to_string(copy.line)));
    }
  }
  return out;
}

void FindInlinedCopies(const void* entry, InlinedCopies* out) {
  *out = InlinedCopies();
  Dl_info dl;
  struct link_map* home = nullptr;
  if (!dladdr1(entry, &dl, reinterpret_cast<void**>(&home), RTLD_DL_LINKMAP) || !home) {
    out->why = "no loaded module contains it";
    return;
  }
  std::lock_guard<std::mutex> lock(g_mutex);
  ModuleIndex* own = IndexOf(home);
  const std::string module = (home->l_name && *home->l_name) ? home->l_name : "the executable";
  if (!own->dwarf) {
    out->why = module + " has no debug information; build the code under test with -g "
               "(mockitnow_instrument adds it)";
    return;
  }
  auto fn = own->entries.find(reinterpret_cast<Dwarf_Addr>(entry) - own->bias);
  if (fn == own->entries.end()) {
    out->why = "its translation unit in " + module +
               " has no debug information; build the code under test with -g "
               "(mockitnow_instrument adds it)";
    return;
  }
  out->checked = true;
  std::set<std::pair<const ModuleIndex*, std::size_t>> seen;
  auto add = [&](const ModuleIndex& index, std::size_t i) {
    if (seen.insert({&index, i}).second) out->copies.push_back(Describe(index, index.sites[i]));
  };
  auto range = own->by_key.equal_range(fn->second.key);
  for (auto it = range.first; it != range.second; ++it) add(*own, it->second);
  if (fn->second.linkage.empty()) return;
  // An external function may also be inlined in other units and modules
  // (an inline function of a header); those name it by linkage name.
  struct link_map* first = home;
  while (first->l_prev) first = first->l_prev;
  for (struct link_map* lm = first; lm; lm = lm->l_next) {
    if (lm != first && (!lm->l_name || lm->l_name[0] != '/')) continue;  // the vdso
    ModuleIndex* index = IndexOf(lm);
    if (!index->dwarf) continue;
    auto named = index->by_linkage.equal_range(fn->second.linkage);
    for (auto it = named.first; it != named.second; ++it) add(*index, it->second);
  }
}

}  // namespace internal
}  // namespace MockItNow
