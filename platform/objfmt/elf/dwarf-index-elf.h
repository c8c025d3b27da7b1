// The DWARF of the loaded modules (libdw), indexed once per module per
// process, and the few DIE readers that its two users share: finding the
// inlined copies of a registered function (inlined-dwarf-elf.cpp) and
// describing its signature (signature-dwarf-elf.cpp). Internal to
// platform/elf.
#ifndef MOCKITNOW_PLATFORM_OBJFMT_ELF_DWARF_INDEX_ELF_H_
#define MOCKITNOW_PLATFORM_OBJFMT_ELF_DWARF_INDEX_ELF_H_

#include <dwarf.h>
#include <elfutils/libdw.h>
#include <elfutils/libdwfl.h>
#include <link.h>

#include <cstddef>
#include <mutex>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace MockItNow {
namespace internal {
namespace dwarf_index {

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

// An attribute's string, "" where the DIE has none.
std::string_view AttrString(Dwarf_Die* die, unsigned name);
std::string_view LinkageName(Dwarf_Die* die);
// The subprogram a concrete DIE (an out-of-line copy, an inlined one) is an
// instance of.
Dwarf_Die Origin(Dwarf_Die die);
// The source file a function was declared in, else its unit's name.
std::string SourceFile(Dwarf_Die* die);

// The indexes are built on first use and shared by every thread that
// registers: this one lock guards them and every DIE read through them.
extern std::mutex g_mutex;
// The loaded module holding `entry` (null: none), and how messages name it.
struct link_map* HomeOf(const void* entry);
std::string ModuleName(const struct link_map* lm);
// The index of a loaded module, read on first use (under g_mutex).
ModuleIndex* IndexOf(const struct link_map* lm);
// The module of `entry` and its index (under g_mutex), or null with `why`.
ModuleIndex* ModuleOf(const void* entry, std::string* module, std::string* why);

}  // namespace dwarf_index
}  // namespace internal
}  // namespace MockItNow

#endif  // MOCKITNOW_PLATFORM_OBJFMT_ELF_DWARF_INDEX_ELF_H_
