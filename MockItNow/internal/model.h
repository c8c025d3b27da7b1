// The untyped data model of a mocking session: a registered function
// (Registration), an expectation's signature-independent part
// (ExpectationBase), what registration learns from a mocked function's type
// (SignatureInfo), and the objects a RECORD call can be given in place of an
// argument (OutSlotBase). The typed pieces (typed.h) derive from these.
// Users must not use this header directly.
#ifndef MOCKITNOW_INTERNAL_MODEL_H_
#define MOCKITNOW_INTERNAL_MODEL_H_

#include <any>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <exception>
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
// Defined by the backend that has any (internal/backend/); opaque elsewhere.
struct BackendEnds;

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

// How many calls an expectation takes, with one set of verbs for the record
// and replay handles and the direct API. AtLeast(a).AtMost(b), in either
// order, means a..b; AtMost(n) alone allows zero calls.
class Cardinality {
 public:
  void Exactly(unsigned n) { min_ = max_ = n; }
  void AtLeast(unsigned n) {
    min_ = n;
    if (!at_most_) max_ = ~0u;
    at_least_ = true;
  }
  void AtMost(unsigned n) {
    max_ = n;
    if (!at_least_ || min_ > n) min_ = at_least_ ? n : 0;
    at_most_ = true;
  }
  void AnyNumber() {
    min_ = 0;
    max_ = ~0u;
  }
  unsigned min() const { return min_; }
  unsigned max() const { return max_; }

 private:
  unsigned min_ = 1, max_ = 1;
  bool at_least_ = false, at_most_ = false;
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
  bool vector_args = true;             // SignatureInfo::vector_args
  Session* session = nullptr;
  SourceLoc loc;
  unsigned calls = 0;                  // calls seen while registered
  std::unique_ptr<ExpectationBase> default_behaviour;
  // What the backend needs of the signature beyond `target` (null for
  // fentry; internal/backend/) and its own per-function state, opaque here
  // (instrument-functions: where the arguments are at its hook).
  const BackendEnds* backend_ends = nullptr;
  std::shared_ptr<const void> backend_state;
  // Why this function's arguments were not read (empty: the generic reason).
  std::string args_unread;
  bool backend_reported = false;       // a backend warning was given once
  // Calls from other threads (InterceptAllThreads) inside this mock: from
  // the dispatcher until the mock has finished (CallFrameScope; PinScope in
  // the instrument-functions backend). The Mocker's end
  // waits for them before it frees anything.
  std::atomic<unsigned> in_flight{0};
  // Non-empty: the compiler inlined copies of this function into callers,
  // whose calls bypass the mock; said at registration and repeated in its
  // "Missing call" failures, where it is the likely reason.
  std::string inlined_hint;
};

class ExpectationBase;
// A handle (CallHandle) is about to change `e`: outside RECORD, what the
// thunks answer in place for its session is taken back. (expectations.cpp)
void ExpectationEdited(ExpectationBase* e);

// How one parameter (`this` included) is passed, as the typed layer sees it.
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
  // True when every call this expectation takes only returns one constant
  // that travels in the integer return register (an integer, enum, pointer
  // or reference: no out-parameter, no spy, no callable), with `*bits` its
  // value widened as a compiled function widens it. The x86-64 thunks then
  // give that answer themselves, without entering C++: the fast redirect's
  // entry and the hook (__fentry__, _penter) after its site filter (see
  // mockitnow_fast_answer and mockitnow_site_answer in src/dispatch.cpp).
  virtual bool ConstantAnswer(std::uint64_t* bits) const {
    (void)bits;
    return false;
  }
  // An expected call the x86-64 System V thunks can answer themselves when
  // it is an ordered replay's next one (src/replay_in_place.cpp): told by
  // the integer argument registers alone, each compared with `value` under
  // `mask` (the argument's width; 0 for an ignored one; `value` is masked
  // already), `this` first for a member, and answered by `bits` in the
  // integer return register alone.
  struct ConstantCall {
    static constexpr unsigned kArgs = 4;  // registers compared
    std::uint64_t value[kArgs] = {};
    std::uint64_t mask[kArgs] = {};
    std::uint64_t bits = 0;
  };
  // True when every call this expectation takes is such a call: parameters
  // of integer, enum or pointer type by value (not C strings, which match
  // by content), at most ConstantCall::kArgs, each matched by a value or
  // ignored; the default calling convention; a ConstantAnswer or nothing
  // to return (void, or the zero an unanswered call returns); no
  // out-parameter, spy or callable.
  virtual bool ConstantCallOf(ConstantCall* call) const {
    (void)call;
    return false;
  }

  void SetThrow(std::exception_ptr e);
  void SetCallOriginal() { action_ = ActionKind::kCallOriginal; }

  Registration* reg() const { return reg_; }
  const SourceLoc& loc() const { return loc_; }
  void set_loc(SourceLoc loc) { loc_ = std::move(loc); }
  std::string Where() const;  // "file:line" plus "call N of the RECORD block"
  // A usage error about this expectation, reported at its source line.
  void ReportUsage(const std::string& message);

  Cardinality times;
  unsigned count = 0;
  bool recorded = false;   // from a RECORD block (ordered by default)
  bool in_order = false;   // takes part in the ordered sequence
  int record_index = 0;    // 1-based position within its RECORD block

  bool Saturated() const { return count >= times.max(); }
  bool Satisfied() const { return count >= times.min(); }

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
  RecordScopeState* previous = nullptr;
};

// Thrown by a trampoline during RECORD when it cannot produce a return value
// (reference or non-default-constructible type). Caught by EXPECT_RETURN;
// escaping a bare RECORD call, its message tells the user what to write.
class RecordAbort : public UsageError {
 public:
  using UsageError::UsageError;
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
  std::size_t arity;  // user-visible arguments (no `this`)
  std::string (*pretty_params)();  // "(int, std::string const&) const"
  // For backends that cannot mock every signature (RefuseSignature).
  const std::type_info* ret_type;
  std::size_t ret_size;            // 0 for void
  bool ret_is_class;               // class or union returned by value
  bool ret_trivially_copyable;
  // Bytes of the widest GCC vector type (__m128, __m256d, __m512 ...)
  // passed or returned by value; 0 if none.
  std::size_t max_vector_size;
  // Some parameter may arrive in a vector register (MayUseVectorRegister):
  // false lets the fast redirect's entry skip saving them.
  bool vector_args;
  // The convention passes arguments in registers (i386 regparm, fastcall,
  // thiscall), so a hook that runs after the prologue cannot read them.
  bool register_args;
  // How each parameter is passed, for the debug-information checks and the
  // backends that read arguments themselves.
  const ArgSpec* arg_specs;        // one per parameter, `this` first
  std::size_t arg_count;           // including `this`
  const BackendEnds* backend_ends; // see Registration
};

// The expectation that takes `reg`'s calls no other one takes (REGISTER's
// DefaultReturn and friends): made by `make` the first time, for any number
// of calls, at the registration's source line.
ExpectationBase& DefaultBehaviour(Registration* reg,
                                  std::unique_ptr<ExpectationBase> (*make)(Registration*));

// Why the arguments of `reg` could not be read, for messages.
std::string NoArgsReason(const Registration* reg);

}  // namespace internal
}  // namespace MockItNow

#endif  // MOCKITNOW_INTERNAL_MODEL_H_
