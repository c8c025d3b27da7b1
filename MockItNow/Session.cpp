// The session core: registration, the dispatcher's lookup table, choosing the
// expectation a call meets, verification and the failure messages.
//
// This file is compiled without instrumentation. It still runs under a
// GuardScope wherever it can be reached from a hook, because inline library
// code it uses may be the instrumented copy from a code-under-test object.
#include <cxxabi.h>
#include <dlfcn.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <mutex>
#include <sstream>
#include <thread>

#include "MockItNow/MockItNow.h"
#include "MockItNow/internal/platform.h"

extern "C" {
__attribute__((visibility("hidden"))) unsigned char mockitnow_active = 0;
__attribute__((visibility("hidden"))) unsigned char mockitnow_site_filter[1 << 16] = {};
}

namespace MockItNow {

const char* KindName(Failure::Kind kind) {
  switch (kind) {
    case Failure::Kind::kUnexpectedCall: return "unexpected call";
    case Failure::Kind::kWrongArguments: return "wrong arguments";
    case Failure::Kind::kMissingCall: return "missing call";
    case Failure::Kind::kTooManyCalls: return "too many calls";
    case Failure::Kind::kWrongOrder: return "wrong order";
    case Failure::Kind::kUsage: return "usage error";
  }
  return "failure";
}

namespace {

std::atomic<int> g_failures{0};
std::atomic<bool> g_exit_hook{false};

void FailExit() {
  if (g_failures.load() > 0) {
    std::fprintf(stderr, "MockItNow: %d failure(s) reported; exiting with status 1\n",
                 g_failures.load());
    std::fflush(nullptr);  // _Exit does not flush stdio
    std::_Exit(1);
  }
}

class StderrReporter : public Reporter {
 public:
  void ReportFailure(const Failure& f) override {
    if (!g_exit_hook.exchange(true)) std::atexit(&FailExit);
    ++g_failures;
    std::fprintf(stderr, "%s:%d: MockItNow failure (%s)\n%s\n", f.file.c_str(), f.line,
                 KindName(f.kind), f.message.c_str());
    std::fflush(stderr);
  }
};

StderrReporter g_stderr_reporter;
std::atomic<Reporter*> g_reporter{nullptr};

// Without a test harness nothing catches a UsageError (REGISTER of a function
// that is not instrumented, a second Mocker, ...), and the process would end
// in std::terminate with exit status 134. The promise is a message and exit
// status 1: when the error reaches terminate and no harness reporter is
// installed, print it and exit 1. Everything else goes to the handler that
// was there before.
std::terminate_handler g_previous_terminate = nullptr;

[[noreturn]] void TerminateOnUsageError() {
  if (std::exception_ptr e = std::current_exception()) {
    try {
      std::rethrow_exception(e);
    } catch (const UsageError& error) {
      if (g_reporter.load() == nullptr) {
        std::fprintf(stderr,
                     "%s\nMockItNow: usage error with no test harness to report it; "
                     "exiting with status 1\n",
                     error.what());
        std::fflush(nullptr);
        std::_Exit(1);
      }
    } catch (...) {
    }
  }
  if (g_previous_terminate) g_previous_terminate();
  std::abort();
}

struct InstallTerminateHandler {
  InstallTerminateHandler() { g_previous_terminate = std::set_terminate(&TerminateOnUsageError); }
} g_install_terminate_handler;

}  // namespace

Reporter* SetReporter(Reporter* reporter) {
  Reporter* old = g_reporter.exchange(reporter);
  return old ? old : &g_stderr_reporter;
}

Reporter* GetReporter() {
  Reporter* r = g_reporter.load();
  return r ? r : &g_stderr_reporter;
}

namespace internal {

namespace {

std::atomic<Session*> g_all_threads_session{nullptr};
std::once_flag g_platform_once;

// mockitnow_active is 1 while any session has a registration. Sessions on
// several threads come and go at once: the count and the byte change
// together under one lock, so the byte is never left 0 while a session
// still counts (the thunk reads it with a plain load; on x86 an ordered
// store is all it needs). Only these transitions take the lock.
std::mutex g_active_mutex;
int g_active_sessions = 0;
void ActiveAdd(int delta) {
  std::lock_guard<std::mutex> lock(g_active_mutex);
  g_active_sessions += delta;
  __atomic_store_n(&mockitnow_active, g_active_sessions > 0 ? 1 : 0, __ATOMIC_RELEASE);
}

// Calls from other threads reach a session through g_all_threads_session.
// Between loading that pointer and taking the registration's in_flight
// count, such a call holds a pin: g_pins[slot], slot = g_pin_epoch & 1 when
// it started. A Mocker's end unpublishes its session, then waits for every
// pin taken before (WaitForPins): after that, each call that found the
// session holds an in_flight count, and later calls cannot find it. The two
// counters with the epoch flipped in between keep new pins from starving
// the wait (every wait is for pins taken before a flip).
std::atomic<unsigned> g_pin_epoch{0};
std::atomic<long> g_pins[2];
std::mutex g_grace_mutex;

template <class Done>
bool WaitUntil(Done done, std::chrono::steady_clock::time_point until) {
  for (unsigned spins = 0; !done(); ++spins) {
    if (std::chrono::steady_clock::now() > until) return false;
    // A few yields, then sleep: a waiting thread that keeps a core busy
    // would keep the call it waits for off it (two cores, threads calling).
    if (spins < 10)
      std::this_thread::yield();
    else
      std::this_thread::sleep_for(std::chrono::microseconds(20));
  }
  return true;
}

bool WaitForPins(std::chrono::steady_clock::time_point until) {
  std::lock_guard<std::mutex> lock(g_grace_mutex);
  for (int flip = 0; flip < 2; ++flip) {
    const unsigned old = g_pin_epoch.fetch_add(1) & 1;
    if (!WaitUntil([old] { return g_pins[old].load() == 0; }, until)) return false;
  }
  return true;
}

// How long a Mocker's end waits for calls on other threads to leave its
// mocks: MOCKITNOW_END_TIMEOUT_MS, default 10 s.
std::chrono::milliseconds EndTimeout() {
  const char* env = std::getenv("MOCKITNOW_END_TIMEOUT_MS");
  long ms = env ? std::strtol(env, nullptr, 10) : 0;
  return std::chrono::milliseconds(ms > 0 ? ms : 10000);
}

// Sessions that cannot be freed (a call on another thread did not leave
// them in time, or the Mocker ended on another thread): kept for the rest
// of the process, reachable (they are no leak), never touched again.
std::mutex g_kept_mutex;
std::vector<Session*>* g_kept = new std::vector<Session*>;
void Keep(Session* s) {
  std::lock_guard<std::mutex> lock(g_kept_mutex);
  g_kept->push_back(s);
}

// This thread's session, if it has a live one: a session whose Mocker was
// destroyed on another thread is kept (never freed) and marked ended, and
// this thread forgets it here.
Session* LiveSession(ThreadState& ts) {
  Session* s = ts.session;
  if (s && s->ended.load(std::memory_order_acquire)) {
    ts.session = nullptr;
    ts.mocker = nullptr;
    s = nullptr;
  }
  return s;
}

// Sessions whose Mocker asked for the fast redirect (SetFastRedirect): kept
// here rather than in Session, so the opt-in costs no change to core.h.
std::mutex g_fast_mutex;
std::vector<const Session*>* g_fast_sessions = new std::vector<const Session*>;
bool WantsFast(const Session* s) {
  std::lock_guard<std::mutex> lock(g_fast_mutex);
  for (const Session* f : *g_fast_sessions)
    if (f == s) return true;
  return false;
}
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

// The thunk's pre-dispatch filter (platform.h): counts per low 16 bits of a
// registered site; 255 is sticky so a saturated slot never reads zero early.
std::mutex g_filter_mutex;
void FilterAdd(const void* site) {
  std::lock_guard<std::mutex> lock(g_filter_mutex);
  unsigned char& slot = mockitnow_site_filter[reinterpret_cast<std::uintptr_t>(site) & 0xffff];
  if (slot < 255) ++slot;
}
void FilterRemove(const void* site) {
  std::lock_guard<std::mutex> lock(g_filter_mutex);
  unsigned char& slot = mockitnow_site_filter[reinterpret_cast<std::uintptr_t>(site) & 0xffff];
  if (slot > 0 && slot < 255) --slot;
}

std::size_t Hash(const void* p, std::size_t mask) {
  auto v = reinterpret_cast<std::uintptr_t>(p);
  v ^= v >> 17;
  v *= static_cast<std::uintptr_t>(0x9E3779B97F4A7C15ull);
  return (v >> 7) & mask;
}

std::string Loc(const SourceLoc& l) { return l.file + ":" + std::to_string(l.line); }

// Where a function without a hook lives, when that is another module than
// the one MockItNow is linked into: getenv is in libc.so.6, which is no code
// under test, and "compile it with -pg -mfentry" is then the wrong advice.
// Empty when the function is in this module (the usual advice fits).
// Appended to the "no hook call" reason, which stays first: a pure virtual's
// slot, say, leads to __cxa_pure_virtual in libstdc++, and that reason is
// still the right one there.
std::string ForeignModuleHint(const void* code) {
  Dl_info self{}, where{};
  if (!code || !dladdr(reinterpret_cast<const void*>(&KindName), &self) ||
      !dladdr(code, &where) || !where.dli_fname || where.dli_fbase == self.dli_fbase) {
    return "";
  }
  std::string path = where.dli_fname;
  std::string base = path.substr(path.find_last_of('/') + 1);
  static const char* const kSystem[] = {"libc.so", "libm.so", "libstdc++.so", "libgcc_s.so",
                                        "libpthread.so", "libdl.so", "librt.so", "ld-linux"};
  bool system = false;
  for (const char* prefix : kSystem) system = system || base.rfind(prefix, 0) == 0;
  if (system) {
    return "; it is defined in " + base + " (" + path +
           "), a system library, which is not code under test and has no hook: mock the "
           "function of your own code that calls it instead";
  }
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


void SetAllThreadsSession(Session* s, bool on) {
  if (on) {
    s->shared = true;
    g_all_threads_session.store(s);
  } else {
    g_all_threads_session.compare_exchange_strong(s, nullptr);
  }
}

}  // namespace internal
}  // namespace MockItNow

// The thunk's slow path lands here: decide in a few loads whether this call
// is redirected, and to which typed trampoline.
extern "C" __attribute__((visibility("hidden"))) void* mockitnow_dispatch(void* site,
                                                                          void*) {
  using namespace MockItNow::internal;
  ThreadState& ts = TS();
  if (ts.guard) return nullptr;
  if (Session* s = ts.session) {
    if (s->ended.load(std::memory_order_relaxed)) {
      LiveSession(ts);  // ended on another thread: forget it
      return nullptr;
    }
    Registration* r = s->Lookup(site);
    if (!r) {
      s->CloneEntered(site);
      return nullptr;
    }
    ts.current = r;
    return r->target;
  }
  // Another thread's session (InterceptAllThreads): pinned (see g_pins)
  // until the registration's in_flight count is taken.
  if (!g_all_threads_session.load(std::memory_order_relaxed)) return nullptr;
  const unsigned slot = g_pin_epoch.load() & 1;
  g_pins[slot].fetch_add(1);
  Registration* r = nullptr;
  if (Session* s = g_all_threads_session.load()) {
    r = s->Lookup(site);
    if (r)
      r->in_flight.fetch_add(1, std::memory_order_relaxed);
    else
      s->CloneEntered(site);
  }
  g_pins[slot].fetch_sub(1, std::memory_order_release);
  if (!r) return nullptr;
  ts.pin = r;  // released by the trampoline when the mock has finished
  ts.current = r;
  return r->target;
}

// The fast redirect's entry lands here (fentry-x86_64-sysv.S): slot k names
// the function, so the owner's own calls take no lookup; every other call
// (another thread, a guard, an ended session, a slot whose owner just left)
// is the ordinary dispatch of the slot's site, the same rules as the thunk.
// The answer is where to jump: the typed target, or the site (real body).
extern "C" __attribute__((visibility("hidden"))) void* mockitnow_fast_dispatch(unsigned k,
                                                                               void* saved) {
  using namespace MockItNow::internal;
  FastSlot& slot = FastSlots()[k];
  ThreadState& ts = TS();
  Session* s = ts.session;
  if (!ts.guard && s && slot.owner.load(std::memory_order_acquire) == s &&
      !s->ended.load(std::memory_order_relaxed)) {
    if (Registration* r = slot.reg.load(std::memory_order_relaxed)) {
      ts.current = r;
      return r->target;
    }
  }
  void* site = const_cast<unsigned char*>(slot.site.load(std::memory_order_relaxed));
  void* target = mockitnow_dispatch(site, saved);
  return target ? target : site;
}

namespace MockItNow {
namespace internal {

// ---------------------------------------------------------------------------
// Names

std::string NoArgsReason(const Registration* reg) {
  if (reg && !reg->args_unread.empty()) {
    return "needs the argument values, which the instrument-functions backend reads "
           "on x86-64 from the debug information, but not for this call: " +
           reg->args_unread +
           "; accept any arguments (IgnoreArgs() / no With()), or build with "
           "MOCKITNOW_BACKEND=fentry";
  }
  return "needs the argument values, which the instrument-functions backend cannot "
         "read on x86-64 (the prologue has already moved them when the hook runs): "
         "accept any arguments (IgnoreArgs() / no With()), or build with "
         "MOCKITNOW_BACKEND=fentry";
}

std::string Demangle(const char* mangled) {
  int status = 0;
  char* out = abi::__cxa_demangle(mangled, nullptr, nullptr, &status);
  if (status != 0 || !out) return mangled;
  std::string s(out);
  std::free(out);
  return s;
}

namespace {
void ReplaceAll(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t pos = 0; (pos = s.find(from, pos)) != std::string::npos;) {
    s.replace(pos, from.size(), to);
    pos += to.size();
  }
}
}  // namespace

std::string Prettify(std::string s) {
  ReplaceAll(s, "std::__cxx11::", "std::");
  ReplaceAll(s, "std::basic_string<char, std::char_traits<char>, std::allocator<char> >",
             "std::string");
  ReplaceAll(s, "std::basic_string_view<char, std::char_traits<char> >",
             "std::string_view");
  ReplaceAll(s, "std::basic_ostream<char, std::char_traits<char> >", "std::ostream");
  ReplaceAll(s, "std::basic_istream<char, std::char_traits<char> >", "std::istream");
  return s;
}

std::string ParamsOf(const std::string& fn_type) {
  // "R (A, B)" possibly followed by " noexcept": take the last top-level (...).
  std::size_t end = fn_type.rfind(')');
  if (end == std::string::npos) return "(?)";
  int depth = 0;
  for (std::size_t i = end + 1; i-- > 0;) {
    if (fn_type[i] == ')') ++depth;
    if (fn_type[i] == '(' && --depth == 0) return fn_type.substr(i, end - i + 1);
  }
  return "(?)";
}

std::string PrintBytes(const void* p, std::size_t n) {
  std::string s = std::to_string(n) + "-byte object <";
  const auto* b = static_cast<const unsigned char*>(p);
  char buf[4];
  for (std::size_t i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "%02X", b[i]);
    if (i) s += (i % 2 == 0) ? "-" : " ";
    s += buf;
  }
  return s + ">";
}

std::string PrintCString(const char* s) {
  if (!s) return "NULL";
  return "\"" + std::string(s) + "\"";
}

std::string PrintPointer(const void* p) {
  if (!p) return "NULL";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%p", p);
  return buf;
}

std::string PrettyTypeName(const std::type_info& type) {
  return Prettify(Demangle(type.name()));
}

// ---------------------------------------------------------------------------
// Expectations

void ExpectationBase::SetThrow(std::exception_ptr e) {
  if (reg_->is_noexcept) {
    reg_->session->ReportUsage(
        "MockItNow: " + reg_->name +
            " is noexcept: an exception thrown by its mock would call "
            "std::terminate, so this throw is refused",
        loc_.file.c_str(), loc_.line);
    return;
  }
  throw_ = std::move(e);
  action_ = ActionKind::kThrow;
}

std::string ExpectationBase::Where() const {
  std::string s = Loc(loc_);
  if (record_index > 0) s += " (call " + std::to_string(record_index) + " of the RECORD block)";
  return s;
}

// ---------------------------------------------------------------------------
// Session

Session::Session(const char* file, int line) : owner(&TS()) {
  std::call_once(g_platform_once, [] { PlatformInit(); });
  loc = {file ? file : "", line};
  tables_.push_back(std::make_unique<Table>(64));
  table_.store(tables_.back().get(), std::memory_order_release);
}

Session::~Session() {
  Session* self = this;
  g_all_threads_session.compare_exchange_strong(self, nullptr);
  Shutdown();
}

bool Session::Unpublish() {
  Session* self = this;
  g_all_threads_session.compare_exchange_strong(self, nullptr);
  if (!shared) return true;  // no other thread ever entered it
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
  ReportUsage("MockItNow: the Mocker created at " + Loc(loc) + " ends while " + busy +
                  " on another thread did not return within " +
                  std::to_string(timeout.count()) +
                  " ms (a mock that blocks?). Its memory is kept, not freed, so those "
                  "calls finish safely; every new call runs the real function. Stop "
                  "the threads before the Mocker ends (MOCKITNOW_END_TIMEOUT_MS sets the "
                  "wait)",
              loc.file.c_str(), loc.line);
  return false;
}

void Session::Shutdown() {
  if (shut_down_) return;
  shut_down_ = true;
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

void Session::Insert(const void* key, Registration* reg) {
  // Puts k -> r in the first free slot of its probe sequence; the value is
  // stored before the key, so a reader that sees the key sees its value.
  auto place = [](Table* t, const void* k, Registration* r) {
    for (std::size_t i = Hash(k, t->mask);; i = (i + 1) & t->mask) {
      if (!t->slots[i].key.load(std::memory_order_relaxed)) {
        t->slots[i].reg.store(r, std::memory_order_relaxed);
        t->slots[i].key.store(k, std::memory_order_release);
        ++t->used;
        return;
      }
    }
  };
  Table* t = table_.load(std::memory_order_relaxed);
  if ((t->used + 1) * 2 > t->mask + 1) {
    // Grow into a new table, published whole; readers of the old one still
    // find every key it had, and it is freed with the session.
    auto grown = std::make_unique<Table>((t->mask + 1) * 2);
    for (std::size_t i = 0; i <= t->mask; ++i)
      if (const void* k = t->slots[i].key.load(std::memory_order_relaxed))
        place(grown.get(), k, t->slots[i].reg.load(std::memory_order_relaxed));
    t = grown.get();
    tables_.push_back(std::move(grown));
    table_.store(t, std::memory_order_release);
  }
  place(t, key, reg);
}

Registration* Session::Lookup(const void* site) const {
  const Table* t = table_.load(std::memory_order_acquire);
  for (std::size_t i = Hash(site, t->mask);; i = (i + 1) & t->mask) {
    const void* k = t->slots[i].key.load(std::memory_order_acquire);
    if (k == site) return t->slots[i].reg.load(std::memory_order_relaxed);
    if (!k) return nullptr;
  }
}

void Session::CloneEntered(const void* site) {
  if (!has_clones_.load(std::memory_order_acquire)) return;
  std::lock_guard<std::mutex> lock(clones_mutex_);
  for (CloneWatch& c : clones_) {
    if (c.site != site || c.reported) continue;
    // F's body (called through) calling its `.part` clone is F running,
    // not a bypass.
    if (TS().running == c.of) return;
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

Registration* Session::RegisterChecked(const void* fn, const char* text,
                                       SignatureInfo sig, const char* file, int line,
                                       const std::string& error, bool reuse) {
  GuardScope guard;
  std::string what = text ? text : "";
  if (!fn) {
    throw UsageError("MockItNow: cannot register " + (what.empty() ? "function" : what) +
                     " at " + file + ":" + std::to_string(line) + ": " +
                     (error.empty() ? "the function address is null" : error));
  }
  std::string name = what;
  if (name.empty()) {
    Dl_info dl;
    if (dladdr(fn, &dl) && dl.dli_sname) {
      name = Prettify(Demangle(dl.dli_sname));
    } else {
      name = PrintPointer(fn);
    }
    name += sig.pretty_params();
  } else {
    name += sig.pretty_params();
  }
  EntryInfo info = DecodeEntry(fn);
  if (!info.site) {
    throw UsageError("MockItNow: cannot mock " + name + " (registered at " + file + ":" +
                     std::to_string(line) + "): " + info.error +
                     ForeignModuleHint(info.entry ? info.entry : fn));
  }
  std::string refused = RefuseSignature(sig);
  if (!refused.empty()) {
    throw UsageError("MockItNow: cannot mock " + name + " (registered at " + file + ":" +
                     std::to_string(line) + "): " + refused);
  }
  if (Registration* existing = Lookup(info.site)) {
    if (*existing->signature != *sig.signature) {
      throw UsageError("MockItNow: " + name + " at " + file + ":" + std::to_string(line) +
                       " names the same code as " + existing->name +
                       " registered at " + Loc(existing->loc) +
                       " with a different signature (identical code folding, or a "
                       "wrong cast?)");
    }
    CodeSymbol code;
    if (!what.empty() && !existing->text.empty() &&
        UnqualifiedName(what) != UnqualifiedName(existing->text) &&
        LookupCodeSymbol(info.entry, &code) && !code.aliases.empty()) {
      throw UsageError("MockItNow: " + name + " at " + file + ":" + std::to_string(line) +
                       " is the same code as " + existing->name + " registered at " +
                       Loc(existing->loc) +
                       ": identical code folding (gcc -fipa-icf, or the linker's "
                       "--icf) merged them, so one mock would answer for both. Build the "
                       "code under test with -fno-ipa-icf (mockitnow_instrument adds it) "
                       "and link the test without --icf");
    }
    if (!reuse) {
      ReportUsage("MockItNow: " + name + " is registered twice: first at " +
                      Loc(existing->loc) + "; the second REGISTER is ignored",
                  file, line);
    }
    return existing;
  }
  std::string pad_error;
  bool fast = false;
  if (info.pad && !(WantsFast(this) ? ArmPadFast(info, &fast, &pad_error)
                                    : ArmPad(info, &pad_error))) {
    throw UsageError("MockItNow: cannot mock " + name + " (registered at " + file + ":" +
                     std::to_string(line) + "): its patchable entry at " +
                     PrintPointer(info.pad) + " could not be patched: " + pad_error);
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
  reg->is_member = sig.is_member;
  reg->arity = sig.arity;
  reg->no_args_decide = sig.no_args_decide;
  reg->no_args_target = sig.no_args_target;
  reg->args_target = sig.args_target;
  reg->session = this;
  reg->loc = {file, line};
  PrepareRegistration(reg.get(), sig);
  Registration* raw = reg.get();
  Insert(raw->site, raw);
  if (info.alias && info.alias != info.site && !Lookup(info.alias)) Insert(info.alias, raw);
  FilterAdd(raw->site);
  if (fast) BindFast(info.pad, raw, this);  // from now on no lookup for this thread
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
  if (fail_on_inlined_copies) {
    ReportUsage(hint, reg->loc.file.c_str(), reg->loc.line);
  } else {
    std::fprintf(stderr, "%s:%d: MockItNow warning\n%s\n", reg->loc.file.c_str(),
                 reg->loc.line, hint.c_str());
    std::fflush(stderr);
  }
}

void Session::AddRecorded(std::unique_ptr<ExpectationBase> e) {
  e->recorded = true;
  e->in_order = true;
  RecordScopeState* st = TS().record_scope;
  if (st) {
    e->set_loc(st->loc);
    st->last = e.get();
  } else {
    e->set_loc(phase_loc);
    e->record_index = ++record_counter;
  }
  last_recorded_ = e.get();
  sequence_.push_back(e.get());
  owned_.push_back(std::move(e));
}

void Session::AddDirect(std::unique_ptr<ExpectationBase> e, bool in_order) {
  e->in_order = in_order;
  if (in_order)
    sequence_.push_back(e.get());
  else
    free_.push_back(e.get());
  owned_.push_back(std::move(e));
}

ExpectationBase* Session::Default(Registration* reg) {
  return reg->default_behaviour ? reg->default_behaviour.get() : nullptr;
}

ExpectationBase* Session::Select(Registration* reg, const void* args,
                                 std::string (*print_args)(const void*)) {
  auto take = [](ExpectationBase* e) {
    ++e->count;
    return e;
  };
  if (phase == Phase::kReplay || phase == Phase::kDone || phase == Phase::kSetup) {
    if (ordered) {
      // The next call must be the first unsaturated expectation, or a later
      // one if everything before it is already satisfied.
      for (std::size_t i = cursor_; i < sequence_.size(); ++i) {
        ExpectationBase* e = sequence_[i];
        bool match = e->reg() == reg && !e->Saturated() && e->Matches(args, nullptr);
        if (match) {
          cursor_ = i;
          return take(e);
        }
        if (!e->Satisfied()) break;
      }
    } else {
      // Saturated expectations never take a call again: skip that prefix, so
      // replaying in (roughly) recorded order stays O(1) per call.
      while (unordered_start_ < sequence_.size() && sequence_[unordered_start_]->Saturated())
        ++unordered_start_;
      for (std::size_t i = unordered_start_; i < sequence_.size(); ++i) {
        ExpectationBase* e = sequence_[i];
        if (e->reg() == reg && !e->Saturated() && e->Matches(args, nullptr)) return take(e);
      }
    }
    for (ExpectationBase* e : free_)
      if (e->reg() == reg && !e->Saturated() && e->Matches(args, nullptr)) return take(e);
  }

  // No expectation takes the call. A default behaviour makes it allowed.
  if (ExpectationBase* d = Default(reg)) return take(d);

  // Explain why, most specific first.
  const std::string actual = print_args(args);
  ExpectationBase* later_match = nullptr;
  ExpectationBase* closest = nullptr;
  std::string why;
  bool any_for_fn = false;
  for (auto* list : {&sequence_, &free_}) {
    for (ExpectationBase* e : *list) {
      if (e->reg() != reg) continue;
      any_for_fn = true;
      if (e->Saturated()) continue;
      if (!later_match && e->Matches(args, nullptr)) later_match = e;
      if (!closest) {
        closest = e;
        e->Matches(args, &why);
      }
    }
  }
  std::ostringstream m;
  SourceLoc where = phase_loc.file.empty() ? loc : phase_loc;
  Failure::Kind kind;
  if (later_match) {
    // Only possible in ordered mode: something earlier is still pending.
    ExpectationBase* pending = nullptr;
    for (std::size_t i = cursor_; i < sequence_.size(); ++i)
      if (!sequence_[i]->Satisfied()) {
        pending = sequence_[i];
        break;
      }
    kind = Failure::Kind::kWrongOrder;
    m << "Call out of order: " << reg->name << "\n"
      << "    Arguments: " << actual << "\n"
      << "  It was recorded at " << later_match->Where() << ", but this call was expected first:\n"
      << "    " << (pending ? pending->reg()->name + " with " + pending->DescribeExpected() +
                                  " recorded at " + pending->Where()
                            : std::string("(none)"));
    where = later_match->loc();
    later_match->count++;  // count it so it is not reported missing as well
    if (later_match->Saturated()) {
      // Skip nothing: the pending call is still reported as missing.
    }
    reg->session->failures++;
    GetReporter()->ReportFailure({kind, m.str(), where.file, where.line});
    ++failures;
    return later_match;
  }
  if (closest) {
    kind = Failure::Kind::kWrongArguments;
    m << "Unexpected arguments in call to " << reg->name << "\n"
      << "    Actual: " << actual << "\n"
      << "  Expected: " << closest->DescribeExpected() << "  (recorded at "
      << closest->Where() << ")\n"
      << "  Mismatch: " << why;
    where = closest->loc();
  } else if (any_for_fn) {
    kind = Failure::Kind::kTooManyCalls;
    unsigned expected = 0;
    ExpectationBase* last = nullptr;
    for (auto* list : {&sequence_, &free_})
      for (ExpectationBase* e : *list)
        if (e->reg() == reg) {
          expected += e->max;
          last = e;
        }
    m << "Too many calls to " << reg->name << "\n"
      << "  Arguments: " << actual << "\n"
      << "  Expected " << expected << " call(s); this is call " << (expected + 1)
      << " (last expectation recorded at " << last->Where() << ")";
    where = last->loc();
  } else {
    kind = Failure::Kind::kUnexpectedCall;
    m << "Unexpected call to " << reg->name << "\n"
      << "  Arguments: " << actual << "\n"
      << "  Nothing was recorded or expected for this function (registered at "
      << Loc(reg->loc) << ")";
    where = reg->loc;
  }
  ++failures;
  GetReporter()->ReportFailure({kind, m.str(), where.file, where.line});
  return nullptr;
}

void Session::Verify() {
  GuardScope guard;
  if (verified) return;
  verified = true;
  for (auto& owned : owned_) {
    ExpectationBase* e = owned.get();
    if (e->Satisfied()) continue;
    std::ostringstream m;
    m << "Missing call to " << e->reg()->name << "\n"
      << "  Expected: " << e->DescribeExpected() << "  (recorded at " << e->Where() << ")\n"
      << "  Called " << e->count << " time(s), expected "
      << (e->min == e->max ? "" : "at least ") << e->min;
    if (!e->reg()->inlined_hint.empty()) m << "\n  " << e->reg()->inlined_hint;
    ++failures;
    GetReporter()->ReportFailure(
        {Failure::Kind::kMissingCall, m.str(), e->loc().file, e->loc().line});
  }
}

void Session::Report(Failure::Kind kind, const std::string& message,
                     const SourceLoc& where) {
  ++failures;
  GetReporter()->ReportFailure({kind, message, where.file, where.line});
}

void Session::ReportUsage(const std::string& message, const char* file, int line) {
  Report(Failure::Kind::kUsage, message, {file ? file : "", line});
}

void Session::EnterPhase(Phase p, const char* file, int line) {
  if (p == Phase::kRecord) {
    if (phase == Phase::kReplay || phase == Phase::kDone) {
      ReportUsage("MockItNow: RECORD after REPLAY; record every call before the "
                  "REPLAY block (one Mocker per record/replay cycle)",
                  file, line);
    }
    record_seen = true;
    record_counter = 0;
  } else if (p == Phase::kReplay) {
    if (!record_seen) {
      ReportUsage("MockItNow: REPLAY without a RECORD block before it; record the "
                  "expected calls first (an empty RECORD {} expects none)",
                  file, line);
    }
    if (phase == Phase::kDone || replay_seen) {
      ReportUsage("MockItNow: a second REPLAY block; each Mocker replays once", file,
                  line);
    }
    replay_seen = true;
    cursor_ = 0;
  }
  phase = p;
  phase_loc = {file, line};
}

void Session::LeavePhase(Phase p, bool unwinding) {
  if (p == Phase::kRecord) {
    if (!unwinding && DropUntakenOutSlots()) {
      ReportUsage("MockItNow: MockItNow::Out() was given to a call that recorded no "
                  "out-parameter from it (a function that is not registered, or a "
                  "parameter taken by value); Out() stands for a pointer or non-const "
                  "reference that the call writes through",
                  phase_loc.file.c_str(), phase_loc.line);
    }
    phase = Phase::kSetup;
  } else if (p == Phase::kReplay) {
    phase = Phase::kDone;
    if (!unwinding) Verify();
  }
}

const OutSlotBase* Session::FindOutSlot(const void* address) const {
  for (auto& s : out_slots_)
    if (s->address() == address) {
      s->taken = true;
      return s.get();
    }
  return nullptr;
}

std::size_t Session::DropUntakenOutSlots() {
  std::size_t n = 0;
  for (auto& s : out_slots_)
    if (!s->taken) {
      s->taken = true;
      ++n;
    }
  return n;
}

OutSlotBase* Session::AddOutSlot(std::unique_ptr<OutSlotBase> slot) {
  out_slots_.push_back(std::move(slot));
  return out_slots_.back().get();
}

Session& RequireSession(const char* what, const char* file, int line) {
  Session* s = LiveSession(TS());
  if (!s) {
    throw UsageError(std::string("MockItNow: ") + what + " at " + file + ":" +
                     std::to_string(line) +
                     " needs a MockItNow::Mocker alive on this thread; declare "
                     "`MockItNow::Mocker mocker;` at the start of the test");
  }
  return *s;
}

Mocker& CurrentMocker(const char* what, const char* file, int line) {
  RequireSession(what, file, line);
  return *static_cast<Mocker*>(TS().mocker);
}

CallHandle LastCall(const char* file, int line) {
  Session& s = RequireSession("LAST_CALL()", file, line);
  (void)s;
  ExpectationBase* last = s.LastRecorded();
  if (!last) {
    s.ReportUsage("MockItNow: LAST_CALL() but no call has been recorded yet", file, line);
  }
  return CallHandle(last);
}

RecordScopeState* BeginRecordScope(const char* macro, const char* file, int line,
                                   const char* text) {
  Session& s = RequireSession(macro, file, line);
  if (s.phase != Phase::kRecord) {
    s.ReportUsage(std::string("MockItNow: ") + macro + "(" + text +
                      ") outside a RECORD block: it records an expected call, so "
                      "put it inside RECORD { ... }",
                  file, line);
    return nullptr;
  }
  auto* st = new RecordScopeState;
  st->loc = {file, line};
  st->text = text;
  st->abort_allowed = true;
  st->previous = TS().record_scope;
  TS().record_scope = st;
  return st;
}

void EndRecordScope(RecordScopeState* st) {
  TS().record_scope = st->previous;
  delete st;
}

ExpectationBase* FinishRecordScope(RecordScopeState* st, const char* macro) {
  if (st->last) return st->last;
  Session& s = *TS().session;
  s.ReportUsage(std::string("MockItNow: ") + macro + "(" + st->text +
                    "): the call did not reach a registered function; REGISTER it, "
                    "build its translation unit with mockitnow_instrument(), and keep "
                    "it out of line (see MOCKITNOW_MOCKABLE)",
                st->loc.file.c_str(), st->loc.line);
  return nullptr;
}

void ReportThrowMismatch(const char* file, int line, const char* statement,
                         const char* type, const char* actual) {
  std::string m = std::string("Expected: ") + statement +
                  " throws an exception of type " + type + ".\n  Actual: " + actual +
                  ".";
  if (Session* s = LiveSession(TS())) ++s->failures;
  GetReporter()->ReportFailure({Failure::Kind::kUsage, m, file, line});
}

const void* ResolveVirtual(const std::type_info& cls, std::size_t offset,
                           const void* object, std::string* error) {
  const void* const* vtable = nullptr;
  if (object) {
    std::memcpy(&vtable, object, sizeof vtable);
  } else {
    std::string sym = std::string("_ZTV") + cls.name();
    const void* v = dlsym(RTLD_DEFAULT, sym.c_str());
    if (!v) {
      *error = "it is a virtual member and the vtable of " + Prettify(Demangle(cls.name())) +
               " is not visible to dlsym; register the implementation through an "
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
  return fn;
}

// ---------------------------------------------------------------------------
// Phases and the Mocker

PhaseScope::PhaseScope(Phase phase, const char* file, int line)
    : session_(&RequireSession(phase == Phase::kRecord ? "RECORD" : "REPLAY", file, line)),
      phase_(phase),
      uncaught_(std::uncaught_exceptions()) {
  GuardScope guard;
  session_->EnterPhase(phase, file, line);
}

PhaseScope::~PhaseScope() {
  GuardScope guard;
  session_->LeavePhase(phase_, std::uncaught_exceptions() > uncaught_);
}

}  // namespace internal

Mocker::Mocker(const char* file, int line) {
  internal::GuardScope guard;
  internal::ThreadState& ts = internal::TS();
  if (internal::LiveSession(ts)) {
    throw UsageError(std::string("MockItNow: a Mocker is created at ") + file + ":" +
                     std::to_string(line) + " while the one created at " +
                     ts.session->loc.file + ":" + std::to_string(ts.session->loc.line) +
                     " is still alive on this thread; one Mocker per test, destroyed "
                     "at the end of its scope");
  }
  s_ = std::make_unique<internal::Session>(file, line);
  ts.session = s_.get();
  ts.mocker = this;
}

Mocker::~Mocker() {
  internal::GuardScope guard;
  internal::ThreadState& ts = internal::TS();
  internal::Session& s = *s_;
  const bool unwinding = std::uncaught_exceptions() > 0;
  // Destroyed on another thread than its own: that thread may still hold
  // the session (TS().session) and must not find freed memory. It is marked
  // ended (that thread forgets it at its next use) and kept.
  const bool foreign = s.owner != &ts;
  if (foreign) {
    s.ended.store(true, std::memory_order_release);
    s.ReportUsage("MockItNow: the Mocker created at " + s.loc.file + ":" +
                      std::to_string(s.loc.line) +
                      " is destroyed on another thread than the one that created it; a "
                      "Mocker must end on its own thread (at the end of its scope there). "
                      "Its mocks are removed and its memory is kept, not freed; calls on "
                      "the creating thread run the real functions from now on",
                  s.loc.file.c_str(), s.loc.line);
  }
  // No thread enters the session from here on; calls from other threads
  // inside its mocks finish first (or, if they do not in time, it is kept).
  const bool drained = s.Unpublish();
  if (!unwinding) {
    if (s.record_seen && !s.replay_seen) {
      s.ReportUsage("MockItNow: a RECORD block without a REPLAY block; the recorded "
                    "calls were never checked",
                    s.loc.file.c_str(), s.loc.line);
    }
    s.Verify();
  }
  if (ts.session == &s) {
    ts.session = nullptr;
    ts.mocker = nullptr;
  }
  if (foreign || !drained) {
    s.Shutdown();  // the real functions run again
    s.ended.store(true, std::memory_order_release);
    internal::Keep(s_.release());
    return;
  }
  s_.reset();
}

void Mocker::SetFastRedirect(bool fast) { internal::SetFast(s_.get(), fast); }

void Mocker::InterceptAllThreads(bool all) {
  s_->intercept_all_threads = all;
  internal::SetAllThreadsSession(s_.get(), all);
}

Mocker* Mocker::Current() {
  internal::LiveSession(internal::TS());
  return static_cast<Mocker*>(internal::TS().mocker);
}

}  // namespace MockItNow
