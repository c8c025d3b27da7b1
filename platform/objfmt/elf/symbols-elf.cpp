// ELF symbol tables of the loaded program and libraries: which function
// symbol starts at an address, which compiler clones of it exist, and every
// function symbol with its translation unit's file (REGISTER_SYMBOL).
//
// gcc copies a function under a suffixed local name: `F.constprop.N` (IPA-CP
// specialised for constant arguments, -O3 / -fipa-cp-clone), `F.part.N` (the
// body after partial inlining), `F.isra.N` (scalar replacement of aggregate
// parameters). Callers in F's translation unit may call a clone directly, so
// a mock of F is bypassed. Registration asks here for F's clones so that the
// dispatcher can report a clone that runs (MockItNow/src/registration.cpp). Only `.symtab` has
// local symbols (`.dynsym` does not), so the file itself is read, once per
// loaded object; a stripped binary simply has no clones to report.
#include <dlfcn.h>
#include <elf.h>
#include <fcntl.h>
#include <link.h>  // ElfW, struct link_map
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "MockItNow/internal/platform.h"
#include "MockItNow/internal/printer.h"

namespace MockItNow {
namespace internal {
namespace {

struct Sym {
  std::uintptr_t address;  // run-time address
  std::string name;        // mangled, with gcc's clone suffixes
  int file = -1;           // local symbols: index in ObjectSymbols::files
  bool local = false;
};

// The function symbols of one loaded object, sorted by address.
struct ObjectSymbols {
  std::vector<Sym> syms;
  // The STT_FILE names: a local symbol follows the STT_FILE of its
  // translation unit, which names it without debug information.
  std::vector<std::string> files;
  // Clone symbols by the name they were cloned from ("F" for "F.part.0").
  std::unordered_map<std::string, std::vector<const Sym*>> clones;
};

bool IsCloneSuffix(const std::string& suffix) {
  for (const char* kind : {".constprop.", ".part.", ".isra."}) {
    if (suffix.find(kind) != std::string::npos) return true;
  }
  return false;
}

// Reads the FUNC symbols of `path`'s .symtab, relocated by `bias`.
void ReadSymtab(const char* path, std::uintptr_t bias, ObjectSymbols* out) {
  int fd = ::open(path, O_RDONLY | O_CLOEXEC);
  if (fd < 0) return;
  struct stat st;
  if (::fstat(fd, &st) != 0 || st.st_size < static_cast<off_t>(sizeof(ElfW(Ehdr)))) {
    ::close(fd);
    return;
  }
  const std::size_t len = static_cast<std::size_t>(st.st_size);
  void* map = ::mmap(nullptr, len, PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);
  if (map == MAP_FAILED) return;
  const auto* base = static_cast<const unsigned char*>(map);
  const auto* eh = reinterpret_cast<const ElfW(Ehdr)*>(base);
  auto in_file = [&](std::size_t off, std::size_t n) { return off <= len && n <= len - off; };
  if (std::memcmp(eh->e_ident, ELFMAG, SELFMAG) == 0 && eh->e_shentsize == sizeof(ElfW(Shdr)) &&
      in_file(eh->e_shoff, std::size_t{eh->e_shnum} * sizeof(ElfW(Shdr)))) {
    const auto* sh = reinterpret_cast<const ElfW(Shdr)*>(base + eh->e_shoff);
    // l_addr is 0 for ET_EXEC (absolute addresses) and the load bias of
    // PIEs and libraries.
    const std::uintptr_t reloc = bias;
    for (unsigned i = 0; i < eh->e_shnum; ++i) {
      if (sh[i].sh_type != SHT_SYMTAB || sh[i].sh_link >= eh->e_shnum) continue;
      const ElfW(Shdr)& strs = sh[sh[i].sh_link];
      if (!in_file(sh[i].sh_offset, sh[i].sh_size) || !in_file(strs.sh_offset, strs.sh_size))
        continue;
      const auto* sym = reinterpret_cast<const ElfW(Sym)*>(base + sh[i].sh_offset);
      const std::size_t n = sh[i].sh_size / sizeof(ElfW(Sym));
      const char* names = reinterpret_cast<const char*>(base + strs.sh_offset);
      int file = -1;
      for (std::size_t k = 0; k < n; ++k) {
        if (sym[k].st_name >= strs.sh_size) continue;
        const char* name = names + sym[k].st_name;
        std::string text(name, strnlen(name, strs.sh_size - sym[k].st_name));
        if ((sym[k].st_info & 0xf) == STT_FILE) {
          file = static_cast<int>(out->files.size());
          out->files.push_back(std::move(text));
          continue;
        }
        if ((sym[k].st_info & 0xf) != STT_FUNC || sym[k].st_shndx == SHN_UNDEF) continue;
        const bool local = (sym[k].st_info >> 4) == STB_LOCAL;
        // Globals come after every local and belong to no STT_FILE.
        out->syms.push_back({reloc + sym[k].st_value, std::move(text), local ? file : -1, local});
      }
    }
  }
  ::munmap(map, len);
  std::sort(out->syms.begin(), out->syms.end(),
            [](const Sym& a, const Sym& b) { return a.address < b.address; });
  for (const Sym& s : out->syms) {
    const std::size_t dot = s.name.find('.');
    if (dot != std::string::npos && dot > 0 && IsCloneSuffix(s.name.substr(dot)))
      out->clones[s.name.substr(0, dot)].push_back(&s);
  }
}

std::mutex g_mutex;
// Keyed by load bias and path: a plugin dlclose()d and loaded again
// elsewhere is read again.
using CacheKey = std::pair<std::uintptr_t, std::string>;
std::map<CacheKey, std::unique_ptr<ObjectSymbols>>& Cache() {
  static auto* cache = new std::map<CacheKey, std::unique_ptr<ObjectSymbols>>;
  return *cache;
}

// The symbols of the object at `path` loaded with `bias` (read on first use).
const ObjectSymbols* SymbolsOf(const std::string& path, std::uintptr_t bias) {
  std::lock_guard<std::mutex> lock(g_mutex);
  auto& slot = Cache()[{bias, path}];
  if (!slot) {
    slot = std::make_unique<ObjectSymbols>();
    ReadSymtab(path.c_str(), bias, slot.get());
  }
  return slot.get();
}

// The symbols of the object that contains `address` (read on first use).
const ObjectSymbols* SymbolsAt(const void* address) {
  Dl_info dl;
  struct link_map* lm = nullptr;
  if (!dladdr1(address, &dl, reinterpret_cast<void**>(&lm), RTLD_DL_LINKMAP) || !lm)
    return nullptr;
  // The main program has an empty l_name (its dli_fname is argv[0], which
  // may be relative or gone): the kernel's link is always right.
  const std::string path = (lm->l_name && *lm->l_name) ? lm->l_name : "/proc/self/exe";
  return SymbolsOf(path, static_cast<std::uintptr_t>(lm->l_addr));
}

int AddModule(struct dl_phdr_info* info, std::size_t, void* arg) {
  auto* modules = static_cast<std::vector<std::pair<std::string, std::uintptr_t>>*>(arg);
  // The main program has an empty name; the vdso has one that is no path.
  const char* name = info->dlpi_name;
  if (!name || !*name) {
    if (modules->empty()) modules->push_back({"/proc/self/exe", info->dlpi_addr});
  } else if (name[0] == '/') {
    modules->push_back({name, info->dlpi_addr});
  }
  return 0;
}

}  // namespace

std::vector<FunctionSymbol> ListFunctionSymbols() {
  std::vector<std::pair<std::string, std::uintptr_t>> modules;
  dl_iterate_phdr(&AddModule, &modules);
  std::vector<FunctionSymbol> out;
  // Messages name the program by its file, not by the kernel's link to it.
  char link[4096];
  const ssize_t n = ::readlink("/proc/self/exe", link, sizeof link - 1);
  const std::string exe = n > 0 ? std::string(link, static_cast<std::size_t>(n)) : "the executable";
  for (const auto& [path, bias] : modules) {
    const ObjectSymbols* obj = SymbolsOf(path, bias);
    for (const Sym& s : obj->syms) {
      // Clones and gcc's local aliases (`F.localalias`) are not names a
      // test means; F itself is listed.
      if (s.name.empty() || s.name.find('.') != std::string::npos) continue;
      FunctionSymbol f;
      f.entry = reinterpret_cast<const void*>(s.address);
      f.symbol = s.name;
      if (s.file >= 0) f.file = obj->files[static_cast<std::size_t>(s.file)];
      f.module = path == "/proc/self/exe" ? exe : path;
      f.local = s.local;
      out.push_back(std::move(f));
    }
  }
  return out;
}

bool LookupCodeSymbol(const void* fn, CodeSymbol* out) {
  const ObjectSymbols* obj = SymbolsAt(fn);
  if (!obj) return false;
  const auto at = reinterpret_cast<std::uintptr_t>(fn);
  const Sym* found = nullptr;
  for (auto it = std::lower_bound(obj->syms.begin(), obj->syms.end(), at,
                                  [](const Sym& s, std::uintptr_t a) { return s.address < a; });
       it != obj->syms.end() && it->address == at; ++it) {
    // Several names may share the address (aliases); prefer one without a
    // suffix, the name callers use.
    if (!found || (found->name.find('.') != std::string::npos &&
                   it->name.find('.') == std::string::npos))
      found = &*it;
  }
  if (!found) return false;
  out->aliases.clear();
  for (auto it = std::lower_bound(obj->syms.begin(), obj->syms.end(), at,
                                  [](const Sym& s, std::uintptr_t a) { return s.address < a; });
       it != obj->syms.end() && it->address == at; ++it) {
    // gcc's own local aliases (`F.localalias`) are F itself, not another function.
    if (&*it != found && it->name != found->name && it->name.find('.') == std::string::npos)
      out->aliases.push_back(it->name);
  }
  out->symbol = found->name;
  out->clones.clear();
  auto it = obj->clones.find(found->name);
  if (it != obj->clones.end()) {
    for (const Sym* s : it->second)
      if (s->address != at) out->clones.push_back({reinterpret_cast<const void*>(s->address), s->name});
  }
  return true;
}

namespace {
int InExecutableSegment(struct dl_phdr_info* info, std::size_t, void* arg) {
  const auto p = *static_cast<std::uintptr_t*>(arg);
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)& ph = info->dlpi_phdr[i];
    const std::uintptr_t start = info->dlpi_addr + ph.p_vaddr;
    if (ph.p_type == PT_LOAD && (ph.p_flags & PF_X) && p >= start && p < start + ph.p_memsz)
      return 1;
  }
  return 0;
}
}  // namespace

bool IsExecutableCode(const void* p) {
  auto address = reinterpret_cast<std::uintptr_t>(p);
  return dl_iterate_phdr(&InExecutableSegment, &address) != 0;
}

namespace {
// i386 PIC PLT stubs jump through %ebx, which holds the module's
// _GLOBAL_OFFSET_TABLE_ (DT_PLTGOT). Found from the module's PT_DYNAMIC; ld.so
// may or may not have relocated d_ptr in place, so a value outside the
// module's mapping gets the load bias added.
struct PltGotQuery {
  std::uintptr_t address;
  std::uintptr_t got = 0;
};
int FindPltGot(struct dl_phdr_info* info, std::size_t, void* arg) {
  auto* q = static_cast<PltGotQuery*>(arg);
  std::uintptr_t lo = ~std::uintptr_t{0}, hi = 0;
  const ElfW(Dyn)* dyn = nullptr;
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)& ph = info->dlpi_phdr[i];
    if (ph.p_type == PT_LOAD) {
      lo = std::min<std::uintptr_t>(lo, info->dlpi_addr + ph.p_vaddr);
      hi = std::max<std::uintptr_t>(hi, info->dlpi_addr + ph.p_vaddr + ph.p_memsz);
    } else if (ph.p_type == PT_DYNAMIC) {
      dyn = reinterpret_cast<const ElfW(Dyn)*>(info->dlpi_addr + ph.p_vaddr);
    }
  }
  if (q->address < lo || q->address >= hi) return 0;  // another module
  for (; dyn && dyn->d_tag != DT_NULL; ++dyn) {
    if (dyn->d_tag != DT_PLTGOT) continue;
    std::uintptr_t v = dyn->d_un.d_ptr;
    if (v < lo || v >= hi) v += info->dlpi_addr;
    q->got = v;
  }
  return 1;
}
}  // namespace

std::uintptr_t ModulePltGot(const void* p) {
  PltGotQuery q{reinterpret_cast<std::uintptr_t>(p)};
  dl_iterate_phdr(&FindPltGot, &q);
  return q.got;
}

const void* LookupGlobalSymbol(const char* name) { return dlsym(RTLD_DEFAULT, name); }

std::string ForeignHookReason(const void* target, const void* hook, bool unbound) {
  if (unbound)
    return "its hook call goes through a PLT entry that is not bound yet "
           "(lazy binding), so where it leads is unknown: link the shared "
           "library with -z now (mockitnow_instrument() does for SHARED and "
           "MODULE targets)";
  return "its entry calls " + PrintPointer(target) + ", not MockItNow's __fentry__ at " +
         PrintPointer(hook) +
         "; another __fentry__ (glibc's profiling hook?) won symbol "
         "resolution: link MockItNow::MockItNow into the executable and "
         "export its symbols (ENABLE_EXPORTS / -rdynamic) when the code "
         "under test is a shared library";
}

bool DescribeAddress(const void* p, AddressInfo* out) {
  Dl_info self{}, where{};
  if (!p || !dladdr(p, &where)) return false;
  out->module = where.dli_fname ? where.dli_fname : "";
  out->own_module = dladdr(reinterpret_cast<const void*>(&DescribeAddress), &self) &&
                    where.dli_fbase == self.dli_fbase;
  out->exported_symbol = where.dli_sname ? where.dli_sname : "";
  return true;
}

}  // namespace internal
}  // namespace MockItNow
