// Where a registered function was inlined, from the DWARF of the loaded
// modules (libdw): a call the compiler inlined never reaches the hook, so a
// mock is silently bypassed there unless registration says so.
//
// The copies come from each module's index (dwarf-index-elf.cpp): those in
// the function's own unit by its abstract DIE, and an external function's
// copies in other units and modules (an `inline` function of a header) by
// its linkage name, in every module.
#include <cxxabi.h>

#include <cstdlib>
#include <cstring>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "MockItNow/internal/platform.h"
#include "platform/objfmt/elf/dwarf-index-elf.h"

namespace MockItNow {
namespace internal {
namespace {

using namespace dwarf_index;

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

std::string BaseName(const char* path) {
  if (!path) return "";
  const char* slash = std::strrchr(path, '/');
  return slash ? slash + 1 : path;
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
      dwarf_getsrcfiles(&cu, &files, &nfiles) == 0 && file < nfiles)
    copy.file = BaseName(dwarf_filesrc(files, file, nullptr, nullptr));
  return copy;
}

// Calls `visit` with the index of every loaded module that has debug
// information (under g_mutex), `any` being one of them. The vdso, which has
// no file to read, is left out.
template <class Visit>
void ForEachIndexed(struct link_map* any, Visit&& visit) {
  struct link_map* first = any;
  while (first->l_prev) first = first->l_prev;
  for (struct link_map* lm = first; lm; lm = lm->l_next) {
    if (lm != first && (!lm->l_name || lm->l_name[0] != '/')) continue;
    ModuleIndex* index = IndexOf(lm);
    if (index->dwarf) visit(*index);
  }
}

// The functions named `name` in one module that the compiler inlined and
// kept no out-of-line copy of (REGISTER_SYMBOL finds no symbol for them),
// each named once, with its first inlined copy.
void AddInlinedOnly(const std::string& name, const ModuleIndex& index,
                    std::vector<std::string>* out) {
  std::set<Dwarf_Off> out_of_line, reported;
  for (const auto& entry : index.entries) out_of_line.insert(entry.second.key);
  for (const auto& [key, site] : index.by_key) {
    Dwarf_Die origin;
    if (out_of_line.count(key) || reported.count(key) ||
        !dwarf_offdie(index.dwarf, key, &origin))
      continue;
    const char* own = dwarf_diename(&origin);
    if (!own || name != own) continue;
    reported.insert(key);
    InlinedCopy copy = Describe(index, index.sites[site]);
    out->push_back(std::string(own) + " (" + BaseName(SourceFile(&origin).c_str()) +
                   "), inlined into " + copy.caller +
                   (copy.file.empty() ? "" : " at " + copy.file + ":" +
                                                 std::to_string(copy.line)));
  }
}

// Both ways of lacking the debug information the copies are looked for in
// have the same remedy.
const char kNeedsDebugInfo[] =
    " has no debug information; build the code under test with -g "
    "(mockitnow_instrument adds it)";

}  // namespace

std::vector<std::string> FindInlinedOnly(const std::string& name) {
  std::vector<std::string> out;
  std::lock_guard<std::mutex> lock(g_mutex);
  struct link_map* any = HomeOf(reinterpret_cast<const void*>(&FindInlinedOnly));
  if (!any) return out;
  ForEachIndexed(any, [&](const ModuleIndex& index) { AddInlinedOnly(name, index, &out); });
  return out;
}

void FindInlinedCopies(const void* entry, InlinedCopies* out) {
  *out = InlinedCopies();
  struct link_map* home = HomeOf(entry);
  if (!home) {
    out->why = "no loaded module contains it";
    return;
  }
  std::lock_guard<std::mutex> lock(g_mutex);
  ModuleIndex* own = IndexOf(home);
  const std::string module = ModuleName(home);
  if (!own->dwarf) {
    out->why = module + kNeedsDebugInfo;
    return;
  }
  auto fn = own->entries.find(reinterpret_cast<Dwarf_Addr>(entry) - own->bias);
  if (fn == own->entries.end()) {
    out->why = "its translation unit in " + module + kNeedsDebugInfo;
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
  ForEachIndexed(home, [&](const ModuleIndex& index) {
    auto named = index.by_linkage.equal_range(fn->second.linkage);
    for (auto it = named.first; it != named.second; ++it) add(index, it->second);
  });
}

}  // namespace internal
}  // namespace MockItNow
