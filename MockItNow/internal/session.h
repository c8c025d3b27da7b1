// One test's mocking session (Session, owned by a Mocker): its phase,
// registrations and expectations, RECORD scopes, and the functions the
// library compiles once (names, record scopes, throw checks).
// Users must not use this header directly.
#ifndef MOCKITNOW_INTERNAL_SESSION_H_
#define MOCKITNOW_INTERNAL_SESSION_H_

#include <any>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <typeinfo>
#include <vector>

#include "MockItNow/Reporter.h"
#include "MockItNow/internal/model.h"
#include "MockItNow/internal/thread_state.h"

namespace MockItNow {
namespace internal {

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

  // Whether any expectation but its default behaviour names `reg`.
  bool HasExpectationsFor(const Registration* reg) const;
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

  Phase phase() const { return phase_; }
  const SourceLoc& loc() const { return loc_; }              // where the Mocker is
  const SourceLoc& phase_loc() const { return phase_loc_; }  // the current block
  // A RECORD block without a REPLAY block: its calls were never checked.
  bool RecordedButNotReplayed() const { return record_seen_ && !replay_seen_; }
  void SetOrdered(bool ordered) { ordered_ = ordered; }
  // Inlined copies of a registered function: a usage failure, not a warning.
  void SetFailOnInlinedCopies(bool fail) { fail_on_inlined_copies_ = fail; }
  bool intercept_all_threads() const { return intercept_all_threads_; }
  void SetInterceptAllThreads(bool all);
  // What a mocked call holds while it runs: the session's mutex when calls
  // from every thread are intercepted, else nothing.
  std::unique_lock<std::recursive_mutex> LockForCall() {
    std::unique_lock<std::recursive_mutex> lock(mutex_, std::defer_lock);
    if (intercept_all_threads_) lock.lock();
    return lock;
  }
  static constexpr std::size_t kMaxMessageBytes = 64 * 1024;
  static constexpr std::size_t kMaxSessionBytes = 1024 * 1024;

  // The Mocker's end, in this order (Mocker::~Mocker): Unpublish (no thread
  // enters the session any more; waits for the calls from other threads
  // that are inside it; false if some did not return in time), then
  // Shutdown (pads disarmed, the hook filter and active flag updated).
  bool Unpublish();
  void Shutdown();
  ThreadState* const owner;          // the creating thread's state
  std::atomic<bool> ended{false};    // ended, but kept (not freed)

 private:
  Phase phase_ = Phase::kSetup;
  bool ordered_ = true;
  bool intercept_all_threads_ = false;
  bool fail_on_inlined_copies_ = false;
  SourceLoc loc_;
  SourceLoc phase_loc_;
  int record_counter_ = 0;
  bool record_seen_ = false;
  bool replay_seen_ = false;
  bool verified_ = false;
  std::size_t reported_bytes_ = 0;  // the text of this session's failures so far
  std::recursive_mutex mutex_;
  bool shared_ = false;  // was ever InterceptAllThreads(true)

  void Insert(const void* key, Registration* reg);
  void WatchClones(const Registration* reg);
  void CheckInlinedCopies(Registration* reg);
  ExpectationBase* Default(Registration* reg);
  // The thunks' answers of an ordered replay's next calls
  // (src/replay_in_place.cpp): before Match, the calls the thunk answered
  // move the cursor on; after Select, the step it answers next.
  void CursorFromReplayInPlace();
  void ReplayInPlaceAfterCall();
  void BuildReplayInPlace();
  // Select's parts: the expectation that takes the call, or the failure.
  ExpectationBase* Match(Registration* reg, const void* args);
  ExpectationBase* Refuse(Registration* reg, const void* args, const std::string& actual);
  // Why no expectation takes a call: one that would if earlier ones had been
  // called (and the first of those still pending), the closest by argument
  // (with the first mismatch), or the last of a function's expectations.
  struct Miss {
    ExpectationBase* later_match = nullptr;
    ExpectationBase* pending = nullptr;
    ExpectationBase* closest = nullptr;
    std::string why;
    ExpectationBase* last = nullptr;
    unsigned expected_calls = 0;
  };
  Miss Explain(Registration* reg, const void* args) const;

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

#endif  // MOCKITNOW_INTERNAL_SESSION_H_
