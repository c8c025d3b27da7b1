// PE/COFF symbol tables of the loaded program and DLLs: which function
// symbol starts at an address, gcc's clones of it, every function symbol
// with its translation unit's file (REGISTER_SYMBOL), and what module an
// address is in.
//
// mingw-w64's linker keeps the COFF symbol table (IMAGE_FILE_HEADER's
// PointerToSymbolTable) in the image file unless it is stripped, with the
// local (C_STAT) symbols and the `.file` records that name each translation
// unit: the same facts ELF's .symtab gives. The loader does not map it, so
// each module's file is read once. Names are Itanium-mangled (mingw gcc and
// clang), so the demangler serves as on Linux, once PE's decoration is off
// (`@@<bytes>` after a __vectorcall symbol; Win32: `_` before every cdecl
// symbol, `@` before a fastcall one, `@<bytes>` after a stdcall or fastcall
// one).
#include <windows.h>
#include <tlhelp32.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "MockItNow/internal/platform.h"
#include "MockItNow/internal/printer.h"
#include "platform/objfmt/pe/dwarf-units-pe.h"

namespace MockItNow {
namespace internal {
namespace {

struct Sym {
  std::uintptr_t address;
  std::string name;  // mangled, with gcc's clone suffixes
  int file = -1;     // index in ObjectSymbols::files
  bool local = false;
  bool code = false;  // in an executable section (else data)
};

struct ObjectSymbols {
  std::vector<Sym> syms;  // sorted by address
  std::vector<std::string> files;
  std::unordered_map<std::string, std::vector<const Sym*>> clones;
};

constexpr std::size_t kSymbolSize = 18;  // sizeof(IMAGE_SYMBOL), unpadded
constexpr bool k32 = sizeof(void*) == 4;

// True if name[at..] is one or more decimal digits.
bool DigitsFrom(const std::string& name, std::size_t at) {
  return at < name.size() && name.find_first_not_of("0123456789", at) == std::string::npos;
}

// PE's decoration taken off a symbol: __vectorcall's `f@@24` (both ports),
// and Win32's `_f`, `_f@8` (stdcall) and `@f@8` (fastcall), all `f`.
void Undecorate(std::string* name) {
  const std::size_t vc = name->rfind("@@");
  if (vc != std::string::npos && vc > 0 && DigitsFrom(*name, vc + 2)) {
    name->erase(vc);
    return;
  }
  if (!k32 || name->empty() || ((*name)[0] != '_' && (*name)[0] != '@')) return;
  name->erase(0, 1);
  const std::size_t at = name->rfind('@');
  if (at != std::string::npos && DigitsFrom(*name, at + 1)) name->erase(at);
}

template <typename T>
bool ReadAt(const std::vector<char>& f, std::size_t at, T* out) {
  if (at + sizeof(T) > f.size()) return false;
  std::memcpy(out, f.data() + at, sizeof(T));
  return true;
}

std::vector<char> ReadFile(const std::string& path) {
  std::vector<char> data;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return data;
  char buf[1 << 16];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) data.insert(data.end(), buf, buf + n);
  std::fclose(f);
  return data;
}

bool IsCloneSuffix(const std::string& suffix) {
  for (const char* kind : {".constprop.", ".part.", ".isra."})
    if (suffix.find(kind) != std::string::npos) return true;
  return false;
}

// A symbol's name: inline (8 bytes, maybe unterminated) or in the string
// table that follows the symbols.
std::string SymbolName(const std::vector<char>& f, std::size_t sym, std::size_t strtab) {
  std::uint32_t zeros, offset;
  ReadAt(f, sym, &zeros);
  if (zeros != 0) return std::string(f.data() + sym, strnlen(f.data() + sym, 8));
  ReadAt(f, sym + 4, &offset);
  if (strtab + offset >= f.size()) return "";
  return std::string(f.data() + strtab + offset);
}

// Gives the symbols whose `.file` name was cut (cut[file]) the name of the
// compile unit holding them, from the image's DWARF; those the debug
// information does not cover keep the cut name.
// `link_bias`: what turns a loaded address into the link-time one DWARF uses.
void NameCutFiles(const std::vector<char>& f, const std::vector<IMAGE_SECTION_HEADER>& sec,
                  std::size_t strtab, std::uintptr_t link_bias, const std::vector<bool>& cut,
                  ObjectSymbols* out) {
  std::vector<DwarfUnit> units = ReadDwarfUnits(f, sec, strtab);
  if (units.empty()) return;
  std::sort(units.begin(), units.end(),
            [](const DwarfUnit& a, const DwarfUnit& b) { return a.low < b.low; });
  std::map<std::string, int> index;
  for (Sym& s : out->syms) {
    if (s.file < 0 || !cut[static_cast<std::size_t>(s.file)]) continue;
    const std::uint64_t at = s.address + link_bias;
    auto u = std::upper_bound(units.begin(), units.end(), at,
                              [](std::uint64_t a, const DwarfUnit& x) { return a < x.low; });
    if (u == units.begin() || at >= (--u)->high) continue;
    auto [it, added] = index.emplace(u->name, static_cast<int>(out->files.size()));
    if (added) out->files.push_back(u->name);
    s.file = it->second;
  }
}

// Reads the symbols of the image at `path`, loaded at `base`.
void ReadSymbols(const std::string& path, std::uintptr_t base, ObjectSymbols* out) {
  const std::vector<char> f = ReadFile(path);
  std::uint32_t pe;
  IMAGE_FILE_HEADER fh;
  if (!ReadAt(f, 0x3c, &pe) || !ReadAt(f, pe + 4, &fh) || fh.PointerToSymbolTable == 0) return;
  const std::size_t sections = pe + 4 + sizeof fh + fh.SizeOfOptionalHeader;
  std::vector<IMAGE_SECTION_HEADER> sec(fh.NumberOfSections);
  for (std::size_t i = 0; i < sec.size(); ++i)
    if (!ReadAt(f, sections + i * sizeof(IMAGE_SECTION_HEADER), &sec[i])) return;
  const std::size_t symtab = fh.PointerToSymbolTable;
  const std::size_t strtab = symtab + kSymbolSize * fh.NumberOfSymbols;
  // Files whose name GNU ld may have cut: clang writes a `.file` name into
  // aux records (not the string table), and ld keeps only 14 characters of
  // the first one, zeroing the rest of it.
  std::vector<bool> cut;
  for (std::size_t i = 0; i < fh.NumberOfSymbols; ++i) {
    const std::size_t at = symtab + i * kSymbolSize;
    std::uint32_t value;
    std::int16_t section;
    std::uint16_t type;
    std::uint8_t storage, aux;
    if (!ReadAt(f, at + 8, &value) || !ReadAt(f, at + 12, &section) ||
        !ReadAt(f, at + 14, &type) || !ReadAt(f, at + 16, &storage) || !ReadAt(f, at + 17, &aux))
      break;
    if (storage == IMAGE_SYM_CLASS_FILE && aux > 0) {
      // The name is in the aux records, or (GNU ld, longer than 18 bytes)
      // in the string table, referred to as a symbol's long name is.
      const std::size_t name = at + kSymbolSize;
      std::uint32_t zeros = 1;
      if (ReadAt(f, name, &zeros) && zeros == 0) {
        out->files.push_back(SymbolName(f, name, strtab));
        cut.push_back(false);
      } else if (name + kSymbolSize * aux <= f.size()) {
        out->files.emplace_back(f.data() + name, strnlen(f.data() + name, kSymbolSize * aux));
        cut.push_back(out->files.back().size() == 14);
      }
    } else if (section > 0 && section <= static_cast<int>(sec.size()) &&
               (storage == IMAGE_SYM_CLASS_EXTERNAL || storage == IMAGE_SYM_CLASS_STATIC)) {
      const IMAGE_SECTION_HEADER& s = sec[static_cast<std::size_t>(section - 1)];
      Sym sym;
      sym.name = SymbolName(f, at, strtab);
      Undecorate(&sym.name);
      sym.address = base + s.VirtualAddress + value;
      sym.local = storage == IMAGE_SYM_CLASS_STATIC;
      sym.code = (s.Characteristics & IMAGE_SCN_MEM_EXECUTE) && (type >> 4) == 2;  // function
      sym.file = out->files.empty() ? -1 : static_cast<int>(out->files.size() - 1);
      // Section symbols (".text") and labels are no functions or data.
      if (!sym.name.empty() && sym.name[0] != '.') out->syms.push_back(std::move(sym));
    }
    i += aux;
  }
  std::sort(out->syms.begin(), out->syms.end(),
            [](const Sym& a, const Sym& b) { return a.address < b.address; });
  IMAGE_OPTIONAL_HEADER opt;  // this process's format: PE32+ on x86-64, PE32 on x86
  if (std::find(cut.begin(), cut.end(), true) != cut.end() &&
      ReadAt(f, pe + 4 + sizeof fh, &opt))
    NameCutFiles(f, sec, strtab, static_cast<std::uintptr_t>(opt.ImageBase) - base, cut, out);
  for (const Sym& s : out->syms) {
    const std::size_t dot = s.name.find('.');
    if (s.code && dot != std::string::npos && IsCloneSuffix(s.name.substr(dot)))
      out->clones[s.name.substr(0, dot)].push_back(&s);
  }
}

std::mutex g_mutex;

std::string ModulePath(HMODULE module) {
  char path[MAX_PATH * 2];
  const DWORD n = GetModuleFileNameA(module, path, sizeof path);
  return n ? std::string(path, n) : std::string();
}

const ObjectSymbols* SymbolsOf(HMODULE module) {
  static auto* cache = new std::map<HMODULE, std::unique_ptr<ObjectSymbols>>;
  std::lock_guard<std::mutex> lock(g_mutex);
  auto& slot = (*cache)[module];
  if (!slot) {
    slot = std::make_unique<ObjectSymbols>();
    ReadSymbols(ModulePath(module), reinterpret_cast<std::uintptr_t>(module), slot.get());
  }
  return slot.get();
}

HMODULE ModuleOf(const void* p) {
  HMODULE module = nullptr;
  if (!GetModuleHandleExA(GET_MODULE_HANDLE_EX_FLAG_FROM_ADDRESS |
                              GET_MODULE_HANDLE_EX_FLAG_UNCHANGED_REFCOUNT,
                          static_cast<LPCSTR>(p), &module))
    return nullptr;
  return module;
}

std::vector<HMODULE> LoadedModules() {
  std::vector<HMODULE> out;
  HANDLE snap = CreateToolhelp32Snapshot(TH32CS_SNAPMODULE, 0);
  if (snap == INVALID_HANDLE_VALUE) return out;
  MODULEENTRY32 m;
  m.dwSize = sizeof m;
  for (BOOL ok = Module32First(snap, &m); ok; ok = Module32Next(snap, &m))
    out.push_back(m.hModule);
  CloseHandle(snap);
  return out;
}

// The symbols at exactly `at`, in address order.
std::pair<std::vector<Sym>::const_iterator, std::vector<Sym>::const_iterator> At(
    const ObjectSymbols* obj, std::uintptr_t at) {
  auto lo = std::lower_bound(obj->syms.begin(), obj->syms.end(), at,
                             [](const Sym& s, std::uintptr_t a) { return s.address < a; });
  auto hi = lo;
  while (hi != obj->syms.end() && hi->address == at) ++hi;
  return {lo, hi};
}

}  // namespace

std::vector<FunctionSymbol> ListFunctionSymbols() {
  std::vector<FunctionSymbol> out;
  for (HMODULE module : LoadedModules()) {
    const ObjectSymbols* obj = SymbolsOf(module);
    const std::string path = ModulePath(module);
    for (const Sym& s : obj->syms) {
      if (!s.code || s.name.find('.') != std::string::npos) continue;
      FunctionSymbol f;
      f.entry = reinterpret_cast<const void*>(s.address);
      f.symbol = s.name;
      if (s.file >= 0) f.file = obj->files[static_cast<std::size_t>(s.file)];
      f.module = path;
      f.local = s.local;
      out.push_back(std::move(f));
    }
  }
  return out;
}

bool LookupCodeSymbol(const void* fn, CodeSymbol* out) {
  HMODULE module = ModuleOf(fn);
  if (!module) return false;
  const ObjectSymbols* obj = SymbolsOf(module);
  const auto at = reinterpret_cast<std::uintptr_t>(fn);
  auto [lo, hi] = At(obj, at);
  const Sym* found = nullptr;
  for (auto it = lo; it != hi; ++it) {
    if (!it->code) continue;
    if (!found || (found->name.find('.') != std::string::npos &&
                   it->name.find('.') == std::string::npos))
      found = &*it;
  }
  if (!found) return false;
  out->symbol = found->name;
  out->aliases.clear();
  for (auto it = lo; it != hi; ++it)
    if (it->code && &*it != found && it->name != found->name &&
        it->name.find('.') == std::string::npos)
      out->aliases.push_back(it->name);
  out->clones.clear();
  auto c = obj->clones.find(found->name);
  if (c != obj->clones.end())
    for (const Sym* s : c->second)
      if (s->address != at) out->clones.push_back({reinterpret_cast<const void*>(s->address), s->name});
  return true;
}

bool IsExecutableCode(const void* p) {
  MEMORY_BASIC_INFORMATION mbi;
  if (!p || VirtualQuery(p, &mbi, sizeof mbi) != sizeof mbi || mbi.State != MEM_COMMIT)
    return false;
  const DWORD exec = PAGE_EXECUTE | PAGE_EXECUTE_READ | PAGE_EXECUTE_READWRITE |
                     PAGE_EXECUTE_WRITECOPY;
  return (mbi.Protect & exec) != 0 && ModuleOf(p) != nullptr;
}

const void* LookupGlobalSymbol(const char* name) {
  for (HMODULE module : LoadedModules()) {
    for (const Sym& s : SymbolsOf(module)->syms)
      if (!s.local && s.name == name) return reinterpret_cast<const void*>(s.address);
  }
  return nullptr;
}

bool DescribeAddress(const void* p, AddressInfo* out) {
  HMODULE module = p ? ModuleOf(p) : nullptr;
  if (!module) return false;
  out->module = ModulePath(module);
  out->own_module = module == ModuleOf(reinterpret_cast<const void*>(&DescribeAddress));
  out->exported_symbol.clear();
  const ObjectSymbols* obj = SymbolsOf(module);
  const auto at = reinterpret_cast<std::uintptr_t>(p);
  auto [lo, hi] = At(obj, at);
  for (auto it = lo; it != hi; ++it)
    if (it->code && !it->local) out->exported_symbol = it->name;
  return true;
}

// PE has no PLT whose stubs address the GOT through %ebx.
std::uintptr_t ModulePltGot(const void*) { return 0; }

// A DLL's hook calls are bound when it is linked: to MockItNow::Hook's stub
// (mockitnow_instrument() links it into SHARED and MODULE targets), which
// jumps to the `_penter` the executable exports once the DLL has loaded.
std::string ForeignHookReason(const void* target, const void* hook, bool unbound) {
  if (unbound)
    return "its hook call goes to MockItNow::Hook's _penter in its DLL, which "
           "found no executable exporting MockItNow's _penter when the DLL "
           "loaded: link MockItNow::MockItNow into the test executable itself, "
           "not into a DLL";
  return "its entry calls " + PrintPointer(target) + ", not MockItNow's _penter at " +
         PrintPointer(hook) +
         ": the module was linked with another _penter (MockItNow::MockItNow "
         "inside a DLL under test, which makes a second dispatcher, or a "
         "profiler's): link MockItNow::Hook into a DLL under test instead "
         "(mockitnow_instrument() does for SHARED and MODULE targets)";
}

// PE images' DWARF is read for compile units only (dwarf-units-pe.cpp):
// inlined copies are not looked for, and registration says so once (a
// note, not a failure).
void FindInlinedCopies(const void*, InlinedCopies* out) {
  *out = InlinedCopies();
  out->why = "MockItNow does not read where functions were inlined from the debug "
             "information of Windows images yet";
}

void DescribeFunction(const void*, DebugFunction* out) {
  *out = DebugFunction();
  out->why = "MockItNow does not read where functions were inlined from the debug "
             "information of Windows images yet";
}

std::vector<std::string> FindInlinedOnly(const std::string&) { return {}; }

}  // namespace internal
}  // namespace MockItNow
