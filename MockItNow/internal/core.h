// Untyped core of a mocking session: registrations, expectations, phases and
// the per-thread state the thunk's dispatcher reads.
//
// Everything here is independent of any mocked signature so that it is
// compiled once, into the library (MockItNow/src/); the typed pieces
// (typed.h) derive from ExpectationBase and only add what needs the types.
// Users must not use this header directly.
#ifndef MOCKITNOW_INTERNAL_CORE_H_
#define MOCKITNOW_INTERNAL_CORE_H_

#include <any>
#include <atomic>
#include <exception>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <typeinfo>
#include <vector>

#include "MockItNow/Reporter.h"

namespace MockItNow {
namespace internal {

class Session;
class ExpectationBase;

enum class Phase { kSetup, kRecord, kReplay, kDone };

// typeid(TypeTag<T>) keeps the references and cv-qualifiers typeid(T) drops.
template <class T>
struct TypeTag {};

struct SourceLoc {
  std::string file;
  int line = 0;
};

// A predicate on one argument, with its parameter type kept for checking.
struct ErasedPredicate {
  const std::type_info* type = nullptr;
  // Whether the value matches; a matcher that explains a mismatch (Google
  // Mock's) writes the explanation to its second argument.
  std::function<bool(const void*, std::string*)> fn;
  std::string description;
  bool foreign = false;  // a matcher of another library: described, not "satisfied"
};

// One registered function.
struct Registration {
  const void* fn = nullptr;            // what the user passed
  const unsigned char* entry = nullptr;
  const unsigned char* site = nullptr; // after the hook call: key and body
  const unsigned char* pad = nullptr;  // patchable pad armed for this one
  void* target = nullptr;              // the typed trampoline
  std::string name;                    // "Inventory::Reserve(int, std::string const&)"
  std::string text;                    // as written in REGISTER: "inv::Reserve"
  const std::type_info* signature = nullptr;
  bool is_noexcept = false;
  bool is_member = false;
  std::size_t arity = 0;               // user-visible arguments (no `this`)
  Session* session = nullptr;
  SourceLoc loc;
  unsigned calls = 0;                  // calls seen while registered
  std::unique_ptr<ExpectationBase> default_behaviour;
  // Backends whose hook cannot read the arguments (instrument-functions on
  // x86-64): decide in the hook, then resume the caller in `no_args_target`.
  int (*no_args_decide)(Registration*) = nullptr;
  void* no_args_target = nullptr;
  // The same backend where debug information says where the arguments are
  // (x86-64 DWARF): the hook copies them (ThreadState::args_call) and
  // resumes the caller in `args_target`, which calls the typed handler.
  void* args_target = nullptr;
  std::shared_ptr<const void> args_plan;  // the backend's per-function plan
  // Why this function's arguments were not read (empty: the generic reason).
  std::string args_unread;
  bool backend_reported = false;       // a backend warning was given once
  // Calls from other threads (InterceptAllThreads) inside this mock: from
  // the dispatcher until the mock has finished (PinScope). The Mocker's end
  // waits for them before it frees anything.
  std::atomic<unsigned> in_flight{0};
  // Non-empty: the compiler inlined copies of this function into callers,
  // whose calls bypass the mock; said at registration and repeated in its
  // "Missing call" failures, where it is the likely reason.
  std::string inlined_hint;
};

// How the typed layer wants one parameter (`this` included) handed over by a
// backend that reads arguments from debug information.
struct ArgSpec {
  enum Kind : unsigned char {
    kValue,     // the bytes of the value: copied
    kReference, // a C++ reference: the value is the referenced object's address
    kIndirect,  // a class passed by invisible reference: the object stays put
  };
  Kind kind;
  std::size_t size;   // sizeof the parameter's (decayed) type
  std::size_t align;
};

// Arguments read in the hook, waiting for the typed target (ThreadState).
struct ArgsCall {
  static constexpr std::size_t kMaxArgs = 16;   // `this` included
  static constexpr std::size_t kMaxBytes = 256; // copied values, aligned
  Registration* reg = nullptr;
  void* ptr[kMaxArgs] = {};  // each parameter's object (into `bytes` for kValue)
  alignas(16) unsigned char bytes[kMaxBytes] = {};
};

// What an expectation does when it is chosen.
enum class ActionKind { kNone, kReturn, kThrow, kCallOriginal, kInvoke };

// One expected call (recorded, direct, spy or a registration default).
class ExpectationBase {
 public:
  explicit ExpectationBase(Registration* reg) : reg_(reg) {}
  virtual ~ExpectationBase() = default;

  // `args` points at the typed std::tuple of references built by the
  // trampoline; `why` receives the first mismatch in words.
  virtual bool Matches(const void* args, std::string* why) const = 0;
  // "(3, "apples")" as expected, with "_" for ignored arguments.
  virtual std::string DescribeExpected() const = 0;

  virtual void IgnoreArg(std::size_t index) = 0;
  virtual void IgnoreArgs() = 0;
  virtual void MatchArgErased(std::size_t index, ErasedPredicate pred) = 0;
  virtual void SetOutErased(std::size_t index, const std::any& value) = 0;
  virtual void SetReturnErased(const std::any& value) = 0;
  virtual const std::type_info& ReturnType() const = 0;
  virtual void* ReturnHolder() = 0;

  void SetThrow(std::exception_ptr e);
  void SetCallOriginal() { action_ = ActionKind::kCallOriginal; }

  Registration* reg() const { return reg_; }
  const SourceLoc& loc() const { return loc_; }
  void set_loc(SourceLoc loc) { loc_ = std::move(loc); }
  std::string Where() const;  // "file:line" plus "call N of the RECORD block"
  // A usage error about this expectation, reported at its source line.
  void ReportUsage(const std::string& message);

  unsigned min = 1, max = 1, count = 0;
  bool recorded = false;   // from a RECORD block (ordered by default)
  bool in_order = false;   // takes part in the ordered sequence
  int record_index = 0;    // 1-based position within its RECORD block
  bool is_default = false; // a registration's default behaviour
  bool is_spy = false;

  bool Saturated() const { return count >= max; }
  bool Satisfied() const { return count >= min; }

 protected:
  Registration* reg_;
  SourceLoc loc_;
  ActionKind action_ = ActionKind::kNone;
  std::exception_ptr throw_;
};

// Pending EXPECT_RETURN / EXPECT_THROW on this thread: the next recorded call
// belongs to it.
struct RecordScopeState {
  SourceLoc loc;
  std::string text;
  ExpectationBase* last = nullptr;
  bool abort_allowed = false;  // the macro catches RecordAbort
  RecordScopeState* previous = nullptr;
};

// Thrown by a trampoline during RECORD when it cannot produce a return value
// (reference or non-default-constructible type). Caught by EXPECT_RETURN;
// escaping a bare RECORD call, its message tells the user what to write.
class RecordAbort : public UsageError {
 public:
  using UsageError::UsageError;
};

// Per-thread state, read by the dispatcher on every slow-path hook.
struct ThreadState {
  bool guard = false;               // inside MockItNow: intercept nothing
  Session* session = nullptr;       // this thread's Mocker, if any
  // The dispatcher hands the registration to the trampoline it jumps to
  // here: a stack, not one word, so that a signal handler's mocked call,
  // made between the two, pushes and pops above the interrupted call's entry
  // and leaves it alone (PushHandoff, PopHandoff). `pin` is the
  // registration whose in_flight count the dispatcher took for a call from
  // another thread than the session's (InterceptAllThreads); the trampoline
  // releases it when the mock has finished.
  struct Handoff {
    Registration* reg = nullptr;
    Registration* pin = nullptr;
  };
  static constexpr unsigned kHandoffs = 8;  // nested handler calls in the window
  Handoff handoff[kHandoffs] = {};
  unsigned handoff_depth = 0;
  // Calls that ran the real function because the stack was full (signal
  // handlers nested deeper than kHandoffs in the window); the Mocker's end
  // reports them.
  unsigned handoff_overflow = 0;
  // The -finstrument-functions backend hands the pin on through here from
  // its hook to the typed target it resumes (TakePin).
  Registration* pin = nullptr;
  RecordScopeState* record_scope = nullptr;
  void* mocker = nullptr;           // the Mocker owning `session`
  // Hooks that run inside the body (instrument-functions, site == entry):
  // call-through lets exactly one entry of this function run for real.
  const void* bypass = nullptr;
  // The registration whose real body this thread is running (call-through),
  // innermost; its own calls into its clones are not a bypass.
  const Registration* running = nullptr;
  // Decided in the hook, performed by the no-argument target.
  struct NoArgsCall {
    Registration* reg = nullptr;
    ExpectationBase* chosen = nullptr;
    bool record = false;
    std::exception_ptr error;
    Registration* pin = nullptr;  // held until Finish (see TakePin)
  } no_args;
  ArgsCall args_call;
};
// Inline so trampolines reach it without a call: constant-initialised and
// trivially destructible, so no guard and no TLS wrapper function.
inline ThreadState& TS() {
  static thread_local ThreadState state;
  return state;
}

// Reserve, then write; read, then release: a signal between any two steps
// finds the stack consistent, its own call using the entries above. The
// signal fences keep the compiler from reordering the steps (a handler runs
// on this thread, so no hardware ordering is needed).
inline bool PushHandoff(ThreadState& ts, Registration* reg, Registration* pin) {
  const unsigned d = ts.handoff_depth;
  if (d >= ThreadState::kHandoffs) {
    ++ts.handoff_overflow;
    return false;
  }
  ts.handoff_depth = d + 1;
  std::atomic_signal_fence(std::memory_order_seq_cst);
  ts.handoff[d].reg = reg;
  ts.handoff[d].pin = pin;
  std::atomic_signal_fence(std::memory_order_seq_cst);
  return true;
}
inline ThreadState::Handoff PopHandoff(ThreadState& ts) {
  const unsigned d = ts.handoff_depth;
  if (d == 0) return {};
  ThreadState::Handoff h = ts.handoff[d - 1];
  std::atomic_signal_fence(std::memory_order_seq_cst);
  ts.handoff_depth = d - 1;
  return h;
}

// The in_flight count the -finstrument-functions hook holds for this call,
// if any (null for a call on the session's own thread); PinScope releases it.
inline Registration* TakePin() {
  ThreadState& ts = TS();
  Registration* reg = ts.pin;
  ts.pin = nullptr;
  return reg;
}
class PinScope {
 public:
  explicit PinScope(Registration* reg) : reg_(reg) {}
  ~PinScope() {
    if (reg_) reg_->in_flight.fetch_sub(1, std::memory_order_release);
  }
  PinScope(const PinScope&) = delete;
  PinScope& operator=(const PinScope&) = delete;

 private:
  Registration* reg_;
};

// Marks `reg`'s real body as running on this thread (call-through).
class RunningScope {
 public:
  explicit RunningScope(const Registration* reg) : ts_(TS()), old_(ts_.running) {
    ts_.running = reg;
  }
  ~RunningScope() { ts_.running = old_; }
  RunningScope(const RunningScope&) = delete;
  RunningScope& operator=(const RunningScope&) = delete;

 private:
  ThreadState& ts_;
  const Registration* old_;
};

// Keeps MockItNow's own code (and whatever instrumented inline code it
// reaches) from being intercepted.
class GuardScope {
 public:
  GuardScope() : ts_(TS()), old_(ts_.guard) { ts_.guard = true; }
  ~GuardScope() { ts_.guard = old_; }
  GuardScope(const GuardScope&) = delete;
  GuardScope& operator=(const GuardScope&) = delete;

 private:
  ThreadState& ts_;
  bool old_;
};

// Lets intercepted calls happen again (call-through to the original body).
class UnguardScope {
 public:
  UnguardScope() : ts_(TS()), old_(ts_.guard) { ts_.guard = false; }
  ~UnguardScope() { ts_.guard = old_; }
  UnguardScope(const UnguardScope&) = delete;
  UnguardScope& operator=(const UnguardScope&) = delete;

 private:
  ThreadState& ts_;
  bool old_;
};

// Storage for MockItNow::Out(value): an object whose address is passed in a
// RECORD call, recognised by the trampoline as an out-parameter.
class OutSlotBase {
 public:
  virtual ~OutSlotBase() = default;
  virtual const void* address() const = 0;
  virtual const std::type_info& type() const = 0;
  virtual std::any value() const = 0;
  // MockItNow::That(matcher) uses the same slots: the object a RECORD call's
  // argument was converted from, recognised by its address (a reference
  // parameter) or by the sentinel value it holds (a by-value one).
  virtual bool IsThat() const { return false; }
  // That(): whether a by-value argument's bytes are this slot's sentinel.
  // `weak`: the type has no value that can serve as a sentinel (bool, a
  // class), so only its type tells it.
  virtual bool Identifies(const void* arg, bool* weak) const {
    (void)arg;
    *weak = false;
    return false;
  }
  // That(): the matcher, as std::function<bool(const D&, std::string*)>,
  // and its description.
  virtual const void* Matcher() const { return nullptr; }
  virtual const std::string& Description() const {
    static const std::string none;
    return none;
  }
  virtual bool Foreign() const { return false; }
  // Set when a recorded call took the slot as an out-parameter; a slot no
  // call took was given to a by-value parameter (or to an unrecorded call).
  mutable bool taken = false;
};

// What registration needs to know about a signature.
struct SignatureInfo {
  const std::type_info* signature;
  void* target;
  bool is_noexcept;
  bool is_member;
  std::size_t arity;
  std::string (*pretty_params)();  // "(int, std::string const&) const"
  // For backends that cannot mock every signature (RefuseSignature).
  const std::type_info* ret_type;
  std::size_t ret_size;            // 0 for void
  bool ret_is_class;               // class or union returned by value
  bool ret_trivially_copyable;
  // Bytes of the widest GCC vector type (__m128, __m256d, __m512 ...)
  // passed or returned by value; 0 if none.
  std::size_t max_vector_size;
  // The convention passes arguments in registers (i386 regparm, fastcall,
  // thiscall), so a hook that runs after the prologue cannot read them.
  bool register_args;
  int (*no_args_decide)(Registration*);
  void* no_args_target;
  // For backends that read arguments from debug information.
  const ArgSpec* arg_specs;        // one per parameter, `this` first
  std::size_t arg_count;           // including `this`
  void* args_target;
};

// Why the arguments of `reg` could not be read, for messages.
std::string NoArgsReason(const Registration* reg);

class Session {
 public:
  Session(const char* file, int line);
  ~Session();

  // Registers code at `fn` (null: `error` says why). `reuse`: an existing
  // registration is fine (Expect/Spy); otherwise registering twice is misuse.
  Registration* RegisterChecked(const void* fn, const char* text, SignatureInfo info,
                                const char* file, int line, const std::string& error,
                                bool reuse);
  Registration* Find(const void* fn) const;
  Registration* Lookup(const void* site) const;  // O(1), the dispatcher's; any thread
  // The dispatcher found no registration at `site`: if it is the entry of a
  // compiler clone of a registered function, called from outside that
  // function, the mock was bypassed: report it (once per clone).
  void CloneEntered(const void* site);

  void AddRecorded(std::unique_ptr<ExpectationBase> e);
  void AddDirect(std::unique_ptr<ExpectationBase> e, bool in_order);
  ExpectationBase* Select(Registration* reg, const void* args,
                          std::string (*print_args)(const void*));
  void Verify();
  void Report(Failure::Kind kind, const std::string& message,
              const SourceLoc& where);
  void ReportUsage(const std::string& message, const char* file, int line);

  // False when the block cannot start (inside a RECORD block): reported,
  // and the enclosing block goes on as if it were not there.
  bool EnterPhase(Phase phase, const char* file, int line);
  void LeavePhase(Phase phase, bool unwinding);

  ExpectationBase* LastRecorded() const { return last_recorded_; }
  const OutSlotBase* FindOutSlot(const void* address) const;
  OutSlotBase* AddOutSlot(std::unique_ptr<OutSlotBase> slot);
  // Counts the Out() and That() slots no recorded call took, and marks them
  // taken; `that` tells whether a That() slot was among them.
  std::size_t DropUntakenOutSlots(bool* that = nullptr);
  // That() slots: the one whose object a reference argument refers to, or
  // the one a by-value argument's value identifies (`ambiguous` when more
  // than one could be it). Marks the slot taken.
  bool HasThatSlots() const { return that_slots_ != 0; }
  const OutSlotBase* FindThatSlot(const void* address, const std::type_info& type) const;
  const OutSlotBase* FindThatByValue(const void* arg, const std::type_info& type,
                                     bool weak_allowed, bool* ambiguous) const;

  Phase phase = Phase::kSetup;
  bool ordered = true;
  bool intercept_all_threads = false;
  bool fail_on_inlined_copies = false;  // inlined copies: usage failure, not a warning
  SourceLoc loc;
  SourceLoc phase_loc;
  int record_counter = 0;
  bool record_seen = false;
  bool replay_seen = false;
  bool verified = false;
  unsigned failures = 0;
  std::size_t reported_bytes = 0;  // the text of this session's failures so far
  static constexpr std::size_t kMaxMessageBytes = 64 * 1024;
  static constexpr std::size_t kMaxSessionBytes = 1024 * 1024;
  std::recursive_mutex mutex;  // taken by trampolines when intercept_all_threads

  // The Mocker's end, in this order (Mocker::~Mocker): Unpublish (no thread
  // enters the session any more; waits for the calls from other threads
  // that are inside it; false if some did not return in time), then
  // Shutdown (pads disarmed, the hook filter and active flag updated).
  bool Unpublish();
  void Shutdown();
  ThreadState* const owner;          // the creating thread's state
  std::atomic<bool> ended{false};    // ended, but kept (not freed)
  bool shared = false;               // was ever InterceptAllThreads(true)

 private:
  void Insert(const void* key, Registration* reg);
  void WatchClones(const Registration* reg);
  void CheckInlinedCopies(Registration* reg);
  ExpectationBase* Default(Registration* reg);

  std::vector<std::unique_ptr<Registration>> regs_;
  std::vector<std::unique_ptr<ExpectationBase>> owned_;
  std::vector<ExpectationBase*> sequence_;  // recorded + in-order direct
  std::vector<ExpectationBase*> free_;      // unordered direct expectations
  std::size_t cursor_ = 0;
  std::size_t unordered_start_ = 0;  // sequence_[0, this) is saturated
  ExpectationBase* last_recorded_ = nullptr;
  std::vector<std::unique_ptr<OutSlotBase>> out_slots_;
  std::size_t that_slots_ = 0;  // how many of them That() made
  // Open-addressing hash table, site -> registration, read by the
  // dispatcher on any thread while the session's thread may insert: a slot's
  // key is stored after its value, a grown table is published whole, and the
  // tables it replaced are kept until the session ends.
  struct Table {
    explicit Table(std::size_t n) : mask(n - 1), slots(new Slot[n]) {}
    struct Slot {
      std::atomic<const void*> key{nullptr};
      std::atomic<Registration*> reg{nullptr};
    };
    std::size_t mask;
    std::size_t used = 0;
    std::unique_ptr<Slot[]> slots;
  };
  std::atomic<Table*> table_{nullptr};
  std::vector<std::unique_ptr<Table>> tables_;  // the current one last
  // gcc clones of registered functions (`F.constprop.0`, `F.part.0`): their
  // own hook sites, watched so that a call that bypasses F's mock is told.
  struct CloneWatch {
    const void* site;
    const unsigned char* pad;          // armed patchable pad, or null
    const Registration* of;
    std::string symbol;                // demangled, "F(int) [clone .constprop.0]"
    bool reported;
  };
  std::vector<CloneWatch> clones_;
  std::mutex clones_mutex_;                 // other threads read clones_
  std::atomic<bool> has_clones_{false};
  bool shut_down_ = false;
};

void SetAllThreadsSession(Session* s, bool on);

// The session of the calling thread; throws UsageError naming `what` if none.
Session& RequireSession(const char* what, const char* file, int line);

// Makes "int (int, std::__cxx11::basic_string<char, ...> const&)" readable.
std::string Demangle(const char* mangled);
std::string Prettify(std::string name);
// The parameter list "(...)" of a demangled function type.
std::string ParamsOf(const std::string& demangled_function_type);

// EXPECT_RETURN / EXPECT_THROW plumbing (null: misuse already reported).
RecordScopeState* BeginRecordScope(const char* macro, const char* file, int line,
                                   const char* text);
void EndRecordScope(RecordScopeState* st);
ExpectationBase* FinishRecordScope(RecordScopeState* st, const char* macro);
void ReportThrowMismatch(const char* file, int line, const char* statement,
                         const char* type, const char* actual);

// Phase block helper behind RECORD / REPLAY.
class PhaseScope {
 public:
  PhaseScope(Phase phase, const char* file, int line);
  ~PhaseScope();
  bool Once() {
    if (done_) return false;
    done_ = true;
    return true;
  }
  PhaseScope(const PhaseScope&) = delete;
  PhaseScope& operator=(const PhaseScope&) = delete;

 private:
  Session* session_;
  Phase phase_;
  bool done_ = false;
  bool entered_ = false;  // false: nested in a RECORD block, reported
  int uncaught_;
};

}  // namespace internal
}  // namespace MockItNow

#endif  // MOCKITNOW_INTERNAL_CORE_H_
