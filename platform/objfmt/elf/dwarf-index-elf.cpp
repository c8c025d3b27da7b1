// The index of a loaded module's DWARF (libdw), read once per process: the
// entry of every out-of-line function (to find the registered one), and
// every inlined copy (DW_TAG_inlined_subroutine with code) by the function
// it is a copy of. A copy names its function through DW_AT_abstract_origin,
// which gcc and clang point at the function's abstract DIE in the same
// unit; the out-of-line definition points there too (or is that DIE itself
// when nothing in its unit inlined it). Copies in other units (an `inline`
// function of a header) have their own abstract DIE, so an external
// function's copies are also indexed by linkage name.
#include "platform/objfmt/elf/dwarf-index-elf.h"

#include <dlfcn.h>

#include <cstdint>
#include <map>
#include <memory>
#include <utility>

namespace MockItNow {
namespace internal {
namespace dwarf_index {

std::string_view AttrString(Dwarf_Die* die, unsigned name) {
  Dwarf_Attribute a;
  const char* s = dwarf_attr_integrate(die, name, &a) ? dwarf_formstring(&a) : nullptr;
  return s ? s : "";
}

std::string_view LinkageName(Dwarf_Die* die) {
  std::string_view s = AttrString(die, DW_AT_linkage_name);
  return s.empty() ? AttrString(die, DW_AT_MIPS_linkage_name) : s;
}

// gcc's out-of-line copy of an inline function points its own inlined
// copies at the abstract copy's children, hence the loop.
Dwarf_Die Origin(Dwarf_Die die) {
  for (int hops = 0; hops < 8; ++hops) {
    Dwarf_Attribute a;
    Dwarf_Die next;
    if (!dwarf_attr(&die, DW_AT_abstract_origin, &a) || !dwarf_formref_die(&a, &next)) break;
    die = next;
  }
  return die;
}

std::string SourceFile(Dwarf_Die* die) {
  if (const char* decl = dwarf_decl_file(die)) return decl;
  Dwarf_Die cu;
  const char* unit = dwarf_diecu(die, &cu, nullptr, nullptr) ? dwarf_diename(&cu) : nullptr;
  return unit ? unit : "";
}

namespace {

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

// An out-of-line function, found by its entry address.
void AddFunction(Dwarf_Die* c, ModuleIndex* index) {
  Dwarf_Addr pc;
  if (!EntryOf(c, &pc)) return;
  Dwarf_Die origin = Origin(*c);
  Function fn{dwarf_dieoffset(&origin), {}, dwarf_dieoffset(c)};
  if (IsExternal(c)) fn.linkage = LinkageName(c);
  index->entries.emplace(pc, fn);
}

// An inlined copy, found by the function it is a copy of.
void AddSite(Dwarf_Die* c, Dwarf_Off caller, ModuleIndex* index) {
  Dwarf_Die origin = Origin(*c);
  const std::size_t i = index->sites.size();
  index->sites.push_back({dwarf_dieoffset(c), caller});
  index->by_key.emplace(dwarf_dieoffset(&origin), i);
  if (IsExternal(&origin)) {
    std::string_view linkage = LinkageName(&origin);
    if (!linkage.empty()) index->by_linkage.emplace(linkage, i);
  }
}

// Only the DIEs that can hold code are entered: namespaces, functions and
// their blocks. Types and variables, most of a unit, are stepped over.
void Walk(Dwarf_Die* parent, Dwarf_Off caller, ModuleIndex* index) {
  Dwarf_Die c;
  if (dwarf_child(parent, &c) != 0) return;
  do {
    switch (dwarf_tag(&c)) {
      case DW_TAG_subprogram:
        if (!HasCode(&c)) break;  // a declaration or an abstract instance
        AddFunction(&c, index);
        Walk(&c, dwarf_dieoffset(&c), index);
        break;
      case DW_TAG_inlined_subroutine:
        if (!HasCode(&c)) break;  // inside an abstract instance: no code
        AddSite(&c, caller, index);
        Walk(&c, dwarf_dieoffset(&c), index);
        break;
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

using CacheKey = std::pair<std::uintptr_t, std::string>;
std::map<CacheKey, std::unique_ptr<ModuleIndex>>& Cache() {
  static auto* cache = new std::map<CacheKey, std::unique_ptr<ModuleIndex>>;
  return *cache;
}

}  // namespace

std::mutex g_mutex;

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

struct link_map* HomeOf(const void* entry) {
  Dl_info dl;
  struct link_map* home = nullptr;
  if (!dladdr1(entry, &dl, reinterpret_cast<void**>(&home), RTLD_DL_LINKMAP)) return nullptr;
  return home;
}

std::string ModuleName(const struct link_map* lm) {
  return (lm->l_name && *lm->l_name) ? lm->l_name : "the executable";
}

ModuleIndex* ModuleOf(const void* entry, std::string* module, std::string* why) {
  struct link_map* home = HomeOf(entry);
  if (!home) {
    *why = "no loaded module contains it";
    return nullptr;
  }
  *module = ModuleName(home);
  return IndexOf(home);
}

}  // namespace dwarf_index
}  // namespace internal
}  // namespace MockItNow
