// A session's registrations: checking what REGISTER was given (hook,
// signature, folded or cloned code, inlined copies), arming and disarming
// patchable pads, and a session's start and end. The table the dispatcher
// looks registrations up in is site_table.cpp.

#include <atomic>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <vector>

#include "MockItNow/MockItNow.h"
#include "MockItNow/src/session_internal.h"
#include "MockItNow/internal/platform.h"

namespace MockItNow {
namespace internal {

namespace {

std::once_flag g_platform_once;

// Where a function without a hook lives, when that is another module than
// the one MockItNow is linked into: getenv is in libc.so.6, which is no code
// under test, and "compile it with -pg -mfentry" is then the wrong advice.
// Empty when the function is in this module (the usual advice fits), and
// for another module's function whose entry calls some other hook
// (`foreign_hook`: that module was built with one, the reason says which).
// Appended to the "no hook call" reason, which stays first: a pure virtual's
// slot, say, leads to __cxa_pure_virtual in libstdc++, and that reason is
// still the right one there.
std::string ForeignModuleHint(const void* code, bool foreign_hook) {
  AddressInfo where;
  if (!DescribeAddress(code, &where) || where.module.empty() || where.own_module) return "";
  const std::string& path = where.module;
  std::string base = path.substr(path.find_last_of("/\\") + 1);
  // Linux's C and C++ runtimes, and Windows' (matched case-blind there).
  static const char* const kSystem[] = {
      "libc.so",      "libm.so",  "libstdc++.so", "libgcc_s.so", "libpthread.so",
      "libdl.so",     "librt.so", "ld-linux",     "kernel32",    "kernelbase",
      "ntdll",        "msvcrt",   "ucrtbase",     "libstdc++-",  "libgcc_s_",
      "libwinpthread"};
  std::string lower = base;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  bool system = false;
  for (const char* prefix : kSystem) system = system || lower.rfind(prefix, 0) == 0;
  if (system) {
    return "; it is defined in " + base + " (" + path +
           "), a system library, which is not code under test and has no hook: mock the "
           "function of your own code that calls it instead";
  }
  if (foreign_hook) return "";
  return "; it is defined in " + base + " (" + path +
         "), another module, which was not built with the hook: build that library "
         "with mockitnow_instrument(), or, if it is not your code under test, mock the "
         "function of your own code that calls it instead";
}

// "hz::IcfA" and "&IcfA" name the same function as far as we can tell from
// the text; "hz::IcfA" and "hz::IcfB" do not.
std::string UnqualifiedName(const std::string& text) {
  std::string t;
  for (char c : text)
    if (c != ' ' && c != '&' && c != '(' && c != ')') t += c;
  const std::size_t colon = t.rfind("::");
  return colon == std::string::npos ? t : t.substr(colon + 2);
}

}  // namespace

// Sessions whose Mocker asked for the fast redirect (SetFastRedirect): kept
// here rather than in Session, so the opt-in costs no change to core.h.
namespace {
std::mutex g_fast_mutex;
std::vector<const Session*>* g_fast_sessions = new std::vector<const Session*>;
bool WantsFast(const Session* s) {
  std::lock_guard<std::mutex> lock(g_fast_mutex);
  for (const Session* f : *g_fast_sessions)
    if (f == s) return true;
  return false;
}
}  // namespace
void SetFast(const Session* s, bool on) {
  std::lock_guard<std::mutex> lock(g_fast_mutex);
  auto& v = *g_fast_sessions;
  for (auto it = v.begin(); it != v.end(); ++it) {
    if (*it == s) {
      if (!on) v.erase(it);
      return;
    }
  }
  if (on) v.push_back(s);
}

Session::Session(const char* file, int line) : owner(&ThisThread()) {
  std::call_once(g_platform_once, [] { PlatformInit(); });
  loc_ = {file ? file : "", line};
  tables_.push_back(std::make_unique<Table>(64));
  table_.store(tables_.back().get(), std::memory_order_release);
}

Session::~Session() {
  SetAllThreadsSession(this, false);
  Shutdown();
}

bool Session::Unpublish() {
  SetAllThreadsSession(this, false);
  if (!shared_) return true;  // no other thread ever entered it
  const std::chrono::milliseconds timeout = EndTimeout();
  const auto until = std::chrono::steady_clock::now() + timeout;
  bool drained = WaitForPins(until);
  drained = drained && WaitUntil(
                           [this] {
                             for (auto& reg : regs_)
                               if (reg->in_flight.load(std::memory_order_acquire)) return false;
                             return true;
                           },
                           until);
  if (drained) return true;
  std::string busy;
  for (auto& reg : regs_) {
    if (unsigned n = reg->in_flight.load()) {
      busy += (busy.empty() ? "" : ", ") + reg->name + " (" + std::to_string(n) + " call" +
              (n == 1 ? "" : "s") + ")";
    }
  }
  if (busy.empty()) busy = "a call that had just found this Mocker";
  ReportUsage("MockItNow: the Mocker created at " + Loc(loc_) + " ends while " + busy +
                  " on another thread did not return within " +
                  std::to_string(timeout.count()) +
                  " ms (a mock that blocks?). Its memory is kept, not freed, so those "
                  "calls finish safely; every new call runs the real function. Stop "
                  "the threads before the Mocker ends (MOCKITNOW_END_TIMEOUT_MS sets the "
                  "wait)",
              loc_.file.c_str(), loc_.line);
  return false;
}

void Session::Shutdown() {
  if (shut_down_) return;
  shut_down_ = true;
  FastAnswersChanged(this);  // before anything they point to goes
  ReplayInPlaceEnded(this);
  SetFast(this, false);
  for (auto& reg : regs_) {
    FilterRemove(reg->site);
    if (reg->pad) {
      UnbindFast(reg->pad, reg.get());  // the slot's calls: the ordinary way
      DisarmPad(reg->pad);              // the NOPs are back
    }
  }
  {
    std::lock_guard<std::mutex> lock(clones_mutex_);
    for (auto& c : clones_) {
      FilterRemove(c.site);
      if (c.pad) DisarmPad(c.pad);
    }
  }
  if (!regs_.empty()) ActiveAdd(-1);
}

void Session::CloneEntered(const void* site) {
  if (!has_clones_.load(std::memory_order_acquire)) return;
  std::lock_guard<std::mutex> lock(clones_mutex_);
  for (CloneWatch& c : clones_) {
    if (c.site != site || c.reported) continue;
    // F's body (called through) calling its `.part` clone is F running,
    // not a bypass.
    if (ThisThread().running == c.of) return;
    GuardScope guard;
    c.reported = true;
    ReportUsage("MockItNow: " + c.symbol + " ran for real: gcc copied " + c.of->name +
                    " (registered at " + Loc(c.of->loc) +
                    ") and a caller in its translation unit called the copy, which "
                    "bypasses the mock. Mark the function MOCKITNOW_MOCKABLE, or build "
                    "the code under test with -fno-ipa-cp-clone -fno-partial-inlining "
                    "(mockitnow_instrument adds both)",
                c.of->loc.file.c_str(), c.of->loc.line);
    return;
  }
}

// Watches the hook sites of gcc's clones of `reg` (see CloneEntered).
void Session::WatchClones(const Registration* reg) {
  CodeSymbol code;
  if (!LookupCodeSymbol(reg->entry, &code)) return;
  for (const CodeClone& clone : code.clones) {
    EntryInfo info = DecodeEntry(clone.entry);
    if (!info.site) continue;  // no hook: nothing of it can be intercepted
    std::string pad_error;
    if (info.pad && !ArmPad(info, &pad_error)) continue;
    std::string suffix = clone.symbol.substr(code.symbol.size());  // ".constprop.0"
    {
      std::lock_guard<std::mutex> lock(clones_mutex_);
      clones_.push_back({info.site, info.pad, reg,
                         reg->name + " [clone " + suffix + "]", false});
    }
    has_clones_.store(true, std::memory_order_release);
    FilterAdd(info.site);
  }
}

Registration* Session::Find(const void* fn) const {
  if (!fn) return nullptr;
  EntryInfo info = DecodeEntry(fn);
  if (!info.site) return nullptr;
  return Lookup(info.site);
}

namespace {

// "Inventory::Reserve(int, std::string const&)": as written in REGISTER, or
// from the symbol table, with the parameters of the signature.
std::string RegistrationName(const void* fn, const std::string& what,
                             const SignatureInfo& sig) {
  std::string name = what;
  if (name.empty()) {
    AddressInfo at;
    name = DescribeAddress(fn, &at) && !at.exported_symbol.empty()
               ? Prettify(Demangle(at.exported_symbol.c_str()))
               : PrintPointer(fn);
  }
  return name + sig.pretty_params();
}

// A second REGISTER of code that is registered already: the same function
// again (fine where `reuse`), or other code folded into it, which one mock
// cannot tell apart.
Registration* RegisteredAgain(Session& s, Registration* existing, const std::string& name,
                              const std::string& what, const EntryInfo& info,
                              const SignatureInfo& sig, const char* file, int line,
                              bool reuse) {
  if (*existing->signature != *sig.signature) {
    throw UsageError("MockItNow: " + name + " at " + Loc({file, line}) +
                     " names the same code as " + existing->name + " registered at " +
                     Loc(existing->loc) +
                     " with a different signature (identical code folding, or a "
                     "wrong cast?)");
  }
  CodeSymbol code;
  if (!what.empty() && !existing->text.empty() &&
      UnqualifiedName(what) != UnqualifiedName(existing->text) &&
      LookupCodeSymbol(info.entry, &code) && !code.aliases.empty()) {
    throw UsageError("MockItNow: " + name + " at " + Loc({file, line}) +
                     " is the same code as " + existing->name + " registered at " +
                     Loc(existing->loc) +
                     ": identical code folding (gcc -fipa-icf, or the linker's "
                     "--icf) merged them, so one mock would answer for both. Build the "
                     "code under test with -fno-ipa-icf (mockitnow_instrument adds it) "
                     "and link the test without --icf");
  }
  if (!reuse) {
    s.ReportUsage("MockItNow: " + name + " is registered twice: first at " +
                      Loc(existing->loc) + "; the second REGISTER is ignored",
                  file, line);
  }
  return existing;
}

}  // namespace

Registration* Session::RegisterChecked(const void* fn, const char* text,
                                       SignatureInfo sig, const char* file, int line,
                                       const std::string& error, bool reuse) {
  GuardScope guard;
  std::string what = text ? text : "";
  if (!fn) {
    throw UsageError("MockItNow: cannot register " + (what.empty() ? "function" : what) +
                     " at " + Loc({file, line}) + ": " +
                     (error.empty() ? "the function address is null" : error));
  }
  const std::string name = RegistrationName(fn, what, sig);
  const std::string cannot = "MockItNow: cannot mock " + name + " (registered at " +
                             Loc({file, line}) + "): ";
  EntryInfo info = DecodeEntry(fn);
  if (!info.site)
    throw UsageError(cannot + info.error +
                     ForeignModuleHint(info.entry ? info.entry : fn, info.foreign_hook));
  std::string refused = RefuseSignature(sig);
  if (!refused.empty()) throw UsageError(cannot + refused);
  if (Registration* existing = Lookup(info.site))
    return RegisteredAgain(*this, existing, name, what, info, sig, file, line, reuse);
  std::string pad_error;
  bool fast = false;
  if (info.pad && !(WantsFast(this) ? ArmPadFast(info, &fast, &pad_error)
                                    : ArmPad(info, &pad_error))) {
    throw UsageError(cannot + "its patchable entry at " + PrintPointer(info.pad) +
                     " could not be patched: " + pad_error);
  }
  auto reg = std::make_unique<Registration>();
  reg->pad = info.pad;
  reg->fn = fn;
  reg->entry = info.entry;
  reg->site = info.site;
  reg->target = sig.target;
  reg->name = name;
  reg->text = what;
  reg->signature = sig.signature;
  reg->is_noexcept = sig.is_noexcept;
  reg->vector_args = sig.vector_args;
  reg->backend_ends = sig.backend_ends;
  reg->session = this;
  reg->loc = {file, line};
  PrepareRegistration(reg.get(), sig);
  Registration* raw = reg.get();
  Insert(raw->site, raw);
  if (info.alias && info.alias != info.site && !Lookup(info.alias)) Insert(info.alias, raw);
  FilterAdd(raw->site);
  if (fast) BindFast(info.pad, raw, this);  // from now on no lookup for this thread
  FastAnswersChanged(this);                  // the slot's answer decided anew
  if (regs_.empty()) ActiveAdd(1);
  regs_.push_back(std::move(reg));
  WatchClones(raw);
  CheckInlinedCopies(raw);
  return raw;
}

// Calls the compiler inlined never reach the hook, so they would run the
// real code silently: said once per registration, from the debug
// information (platform.h: FindInlinedCopies). A warning by default, since
// the test may never exercise those callers; FailOnInlinedCopies(true)
// makes it a usage failure at the REGISTER line.
ExpectationBase& DefaultBehaviour(Registration* reg,
                                  std::unique_ptr<ExpectationBase> (*make)(Registration*)) {
  // The caller changes it next (DefaultReturn, DefaultThrow ...).
  FastAnswersChanged(reg->session);
  if (!reg->default_behaviour) {
    std::unique_ptr<ExpectationBase> e = make(reg);
    e->times.AnyNumber();
    e->set_loc(reg->loc);
    reg->default_behaviour = std::move(e);
  }
  return *reg->default_behaviour;
}

void Session::CheckInlinedCopies(Registration* reg) {
  InlinedCopies found;
  FindInlinedCopies(reg->entry, &found);
  if (!found.checked) {
    static std::atomic<bool> noted{false};
    if (!noted.exchange(true)) {
      std::fprintf(stderr,
                   "%s:%d: MockItNow note: inlined copies of %s (and of any function "
                   "registered later in this process without debug information) could "
                   "not be checked: %s\n",
                   reg->loc.file.c_str(), reg->loc.line, reg->name.c_str(),
                   found.why.c_str());
      std::fflush(stderr);
    }
    return;
  }
  if (found.copies.empty()) return;
  const InlinedCopy& first = found.copies.front();
  std::string hint = "MockItNow: `" + reg->name + "` is inlined into `" + first.caller +
                     "` at " + (first.file.empty() ? "?" : first.file) + ":" +
                     std::to_string(first.line);
  if (found.copies.size() > 1)
    hint += " (and " + std::to_string(found.copies.size() - 1) + " more place" +
              (found.copies.size() > 2 ? "s)" : ")");
  hint += ": calls there run the real code. Keep it out of line (mockitnow_instrument's "
          "default inlining policy, without KEEP_INLINING), or mark it MOCKITNOW_MOCKABLE";
  reg->inlined_hint = hint;
  if (fail_on_inlined_copies_) {
    ReportUsage(hint, reg->loc.file.c_str(), reg->loc.line);
  } else {
    std::fprintf(stderr, "%s:%d: MockItNow warning\n%s\n", reg->loc.file.c_str(),
                 reg->loc.line, hint.c_str());
    std::fflush(stderr);
  }
}

const void* ResolveVirtual(const std::type_info& cls, std::size_t offset,
                           const void* object, std::string* error) {
  const void* const* vtable = nullptr;
  if (object) {
    std::memcpy(&vtable, object, sizeof vtable);
  } else {
    std::string sym = std::string("_ZTV") + cls.name();
    const void* v = LookupGlobalSymbol(sym.c_str());
    if (!v) {
      *error = "it is a virtual member and the vtable of " + Prettify(Demangle(cls.name())) +
               " is not visible in the symbol tables; register the implementation through an "
               "object with REGISTER_VIRTUAL(object, Class::Method), or export the "
               "executable's symbols (ENABLE_EXPORTS)";
      return nullptr;
    }
    // The vtable's address point follows offset-to-top and the typeinfo.
    vtable = reinterpret_cast<const void* const*>(static_cast<const char*>(v) +
                                                   2 * sizeof(void*));
  }
  const void* fn;
  std::memcpy(&fn, reinterpret_cast<const char*>(vtable) + offset, sizeof fn);
  // A pure virtual's slot, where __cxa_pure_virtual is a weak symbol nothing
  // defined (a static mingw-w64 link): there is no function to mock.
  if (!fn)
    *error = "it is a pure virtual function: its slot in the vtable of " +
             Prettify(Demangle(cls.name())) + " is empty; register the override of a "
             "derived class instead";
  return fn;
}

}  // namespace internal
}  // namespace MockItNow
