// MockItNow::Mocker: one test's mocking session, and the handles it returns.
//
// A Mocker lives on the stack of one test. While it is alive, calls to the
// functions registered with it (on the thread that created it) go to
// MockItNow; when it is destroyed it verifies that every expected call was
// made and restores every function. Unregistered functions always run for real.
#ifndef MOCKITNOW_MOCKER_H_
#define MOCKITNOW_MOCKER_H_

#include <any>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "MockItNow/Reporter.h"
#include "MockItNow/internal/core.h"
#include "MockItNow/internal/typed.h"

namespace MockItNow {

using internal::TypeTag;

namespace internal {
template <class T>
struct Identity {
  using type = T;
};
template <class F>
struct MemberClass {};
template <class Sig, class C>
struct MemberClass<Sig C::*> {
  using type = C;
};
// Whether F, one function, is what Overload<Sig> asks for (up to the
// conversions that overload selection itself allows, such as dropping
// noexcept).
template <class Sig, class F, class = void>
struct FitsOverload : std::is_convertible<F, Sig*> {};
template <class Sig, class F>
struct FitsOverload<Sig, F, std::enable_if_t<std::is_member_function_pointer_v<Sig>>>
    : std::is_convertible<F, Sig> {};
template <class Sig, class F>
struct FitsOverload<Sig, F,
                    std::enable_if_t<!std::is_member_function_pointer_v<Sig> &&
                                     std::is_member_function_pointer_v<F>>>
    : std::is_convertible<F, Sig MemberClass<F>::type::*> {};
template <class>
constexpr bool kNever = false;
// What REGISTER, SPY and MOCKITNOW_EXPECT_CALL give back for something that is
// not a mockable function: the type's only use is to say why, in words, as
// the first error (the real handle types would fail first, deep inside).
template <class F>
struct Unmockable {
  using P = std::remove_cv_t<std::remove_pointer_t<F>>;
  static constexpr bool kFunction =
      std::is_function_v<P> || std::is_member_function_pointer_v<F>;
  static constexpr bool kObject = std::is_pointer_v<F> && std::is_class_v<P>;
  static_assert(!kFunction,
                "MockItNow: a variadic function (one declared with ...) cannot be "
                "mocked: its arguments have no types to check or replay. Mock the "
                "function that calls it, or a non-variadic wrapper");
  static_assert(!kObject,
                "MockItNow: a lambda, std::function or other function object is not "
                "a function with an entry to hook: register the function it calls "
                "(or the member function, &Class::operator())");
  static_assert(!std::is_member_object_pointer_v<F>,
                "MockItNow: this names a data member, not a function: only functions "
                "and member functions can be mocked");
  static_assert(kFunction || kObject || std::is_member_object_pointer_v<F>,
                "MockItNow: this is not a function or a member function: REGISTER, "
                "SPY and MOCKITNOW_EXPECT_CALL take the function's name");
};
template <class F, bool = FnTraits<F>::kSupported>
struct HandlesOf {
  using Registered = Unmockable<F>;
  using Expectation = Unmockable<F>;
  using Spy = Unmockable<F>;
};
template <class Sig>
struct NoSuchOverload {
  static_assert(kNever<Sig>,
                "MockItNow: the function has no overload with the signature asked "
                "for (the Sig of NoSuchOverload<Sig> in this error); write it as "
                "declared, e.g. int(int) const or int(int) noexcept");
};
}  // namespace internal

// Selects one overload by signature: a function type (members: with their
// const, ref and noexcept qualifiers), or a member-function-pointer type.
//
//   REGISTER_OVERLOAD(int(int), Parse);             // free or static function
//   REGISTER_OVERLOAD(bool(int) const, Stock::Has); // member function
//   REGISTER_OVERLOAD(int (Codec::*)(int), Codec::Put);  // any member set
//
// The class must be written in the signature when a member's overload set
// also holds a member template: the language deduces no class from a set
// with a template in it, and only a complete target type resolves it.
template <class Sig>
Sig* Overload(Sig* fn) {
  return fn;
}
template <class Sig, class C>
Sig C::*Overload(Sig C::*fn) {
  return fn;
}
template <class MemberPtr,
          class = std::enable_if_t<std::is_member_function_pointer_v<MemberPtr>>>
MemberPtr Overload(typename internal::Identity<MemberPtr>::type fn) {
  return fn;
}
// One function (not a set) of another signature: say so in words.
template <class Sig, class F,
          class = std::enable_if_t<!internal::FitsOverload<Sig, F>::value>>
internal::NoSuchOverload<Sig> Overload(F) {
  return {};
}

// Settings on one expectation, whatever its signature (what RECORD returns).
//
//   EXPECT_RETURN(db.Query("users", nullptr), 3).IgnoreArg(1).Times(2);
class CallHandle {
 public:
  explicit CallHandle(internal::ExpectationBase* e) : e_(e) {}

  // Accept any value for argument `index` (0-based, `this` not counted).
  CallHandle& IgnoreArg(std::size_t index) {
    if (e_) e_->IgnoreArg(index);
    return *this;
  }
  CallHandle& IgnoreArgs() {
    if (e_) e_->IgnoreArgs();
    return *this;
  }
  // Match argument `index` with a predicate taking the argument's type.
  template <class F>
  CallHandle& MatchArg(std::size_t index, F predicate,
                       std::string description = "<predicate>") {
    if (e_) e_->MatchArgErased(index, internal::ErasePredicate(std::move(predicate),
                                                               std::move(description)));
    return *this;
  }
  // Write `value` through out-parameter `index` (pointer or non-const
  // reference) when the call is replayed; that argument is then not matched.
  template <class V>
  CallHandle& SetOut(std::size_t index, V value) {
    if (e_) e_->SetOutErased(index, std::any(internal::Decay<V>(std::move(value))));
    return *this;
  }
  // Return `value` (checked against the function's return type).
  template <class V>
  CallHandle& Return(V value) {
    if (e_) e_->SetReturnErased(std::any(internal::Decay<V>(std::move(value))));
    return *this;
  }
  template <class E>
  CallHandle& Throw(E exception) {
    if (e_) e_->SetThrow(std::make_exception_ptr(std::move(exception)));
    return *this;
  }
  // Run the real function when this call is replayed.
  CallHandle& CallOriginal() {
    if (e_) e_->SetCallOriginal();
    return *this;
  }
  CallHandle& Times(unsigned n) {
    if (e_) e_->min = e_->max = n;
    return *this;
  }
  CallHandle& AtLeast(unsigned n) {
    if (e_) {
      e_->min = n;
      e_->max = ~0u;
    }
    return *this;
  }
  CallHandle& AnyNumber() {
    if (e_) {
      e_->min = 0;
      e_->max = ~0u;
    }
    return *this;
  }
  bool valid() const { return e_ != nullptr; }
  internal::ExpectationBase* get() const { return e_; }

 protected:
  internal::ExpectationBase* e_;
};

// The handle EXPECT_RETURN returns: knows the recorded call's return type.
template <class R>
class TypedCallHandle : public CallHandle {
 public:
  using CallHandle::CallHandle;
  template <class V>
  TypedCallHandle& Return(V&& value) {
    static_assert(!std::is_void_v<R>, "MockItNow: EXPECT_RETURN on a void call; "
                                      "record it as a plain call instead");
    if constexpr (!std::is_void_v<R>) internal::CheckReturnable<R, V>();
    if constexpr (!std::is_void_v<R> && internal::Returnable<R, V>()) {
      if (!e_) return *this;
      if (!internal::KeepsValue<internal::Decay<R>>(value)) {
        e_->ReportUsage("EXPECT_RETURN: " +
                        internal::LossText<internal::Decay<R>>(
                            value, "the return type of " + e_->reg()->name));
        return *this;
      }
      if (e_->ReturnType() != typeid(TypeTag<R>)) {
        // Only copyable values fit in std::any; arrays (string literals) decay;
        // an incomplete type (an opaque handle) is neither.
        using D = std::decay_t<V>;
        if constexpr (internal::kCopyable<D>)
          e_->SetReturnErased(std::any(D(std::forward<V>(value))));
        else
          e_->SetReturnErased(std::any());
        return *this;
      }
      static_cast<internal::ReturnHolder<R>*>(e_->ReturnHolder())
          ->Set(std::forward<V>(value));
    }
    return *this;
  }
};

// Returned by Register: sets what unexpected calls of the function do.
// (Templates on F also take F's calling convention, defaulted, only so that it
// is mangled: see internal/fn_traits.h.)
//
//   REGISTER(Clock::Now).DefaultReturn(1000);   // any call returns 1000
//   REGISTER(Log::Write).DefaultCallOriginal();  // calls run for real
template <class F, internal::CallConv = internal::FnTraits<F>::kConv>
class Registered {
 public:
  using Tr = internal::FnTraits<F>;
  using E = typename Tr::TrampolineT::Expectation;
  Registered(internal::Registration* reg) : reg_(reg) {}

  template <class V>
  Registered& DefaultReturn(V&& value) {
    Default().Return(std::forward<V>(value));
    return *this;
  }
  template <class X>
  Registered& DefaultThrow(X exception) {
    Default().Throw(std::move(exception));
    return *this;
  }
  Registered& DefaultCallOriginal() {
    Default().CallOriginal();
    return *this;
  }
  template <class Fn>
  Registered& DefaultInvoke(Fn fn) {
    Default().Invoke(std::move(fn));
    return *this;
  }
  // Calls made to the function while registered (RECORD calls excluded).
  unsigned CallCount() const { return reg_->calls; }
  const std::string& Name() const { return reg_->name; }
  // The registered function itself (free and static functions): what a test
  // calls in RECORD, or hands to EXPECT_CALL and SPY, when it cannot name
  // the function, as with REGISTER_SYMBOL's internal-linkage functions.
  //
  //   auto parse = REGISTER_SYMBOL(int(const char*), "parse_header");
  //   RECORD { EXPECT_RETURN(parse.Function()("v1"), 2); }
  //   auto spy = SPY(*parse.Function());
  template <class G = F, class = std::enable_if_t<std::is_pointer_v<G>>>
  G Function() const {
    return reinterpret_cast<G>(const_cast<void*>(reg_->fn));
  }

 private:
  E& Default() {
    if (!reg_->default_behaviour) {
      auto e = std::make_unique<E>(reg_);
      e->is_default = true;
      e->AnyNumber();
      e->set_loc(reg_->loc);
      reg_->default_behaviour = std::move(e);
    }
    return static_cast<E&>(*reg_->default_behaviour);
  }
  internal::Registration* reg_;
};

// Calls the original and keeps every call's arguments.
//
//   auto spy = mocker.MakeSpy(&Audit::Write, "Audit::Write");
//   RunCheckout();
//   ASSERT_EQ(spy.CallCount(), 1u);
//   EXPECT_EQ(spy.Arg<0>(0), "checkout");
template <class F, internal::CallConv = internal::FnTraits<F>::kConv>
class Spy {
 public:
  using E = typename internal::FnTraits<F>::TrampolineT::Expectation;
  explicit Spy(E* e) : e_(e) {}
  std::size_t CallCount() const { return e_->captured().size(); }
  // Argument I (0-based, `this` not counted) of call `call` (0-based).
  template <std::size_t I>
  const auto& Arg(std::size_t call) const {
    const auto& stored = std::get<I + E::kThisSlot>(e_->captured().at(call));
    static_assert(!std::is_same_v<std::decay_t<decltype(stored)>, std::monostate>,
                  "MockItNow: this argument type cannot be copied, so spies do not keep it");
    if (!stored) throw UsageError(
          "MockItNow: spy argument was not captured: capturing it " +
          internal::NoArgsReason(e_->reg()));
    return *stored;
  }
  // The object a member function was called on.
  const void* Object(std::size_t call) const {
    static_assert(E::kThisSlot == 1, "MockItNow: Object() is for member functions");
    return *std::get<0>(e_->captured().at(call));
  }

 private:
  E* e_;
};

namespace internal {
template <class F>
struct HandlesOf<F, true> {
  using Registered = ::MockItNow::Registered<F>;
  using Expectation = typename FnTraits<F>::TrampolineT::Expectation&;
  using Spy = ::MockItNow::Spy<F>;
};
}  // namespace internal

namespace internal {
// REGISTER_SYMBOL's lookup (MockItNow/src/symbol.cpp): the entry of the one
// function of the loaded modules' symbol tables that `spec` names, checked
// against the debug information's signature where there is one; `*name` is
// its demangled name without parameters. Throws UsageError otherwise.
const void* FindSymbol(const char* spec, const SignatureInfo& sig, const char* file,
                       int line, std::string* name);
}  // namespace internal

class Mocker {
 public:
  // The defaults record where the Mocker was created, for messages.
  explicit Mocker(const char* file = __builtin_FILE(), int line = __builtin_LINE());
  ~Mocker();
  Mocker(const Mocker&) = delete;
  Mocker& operator=(const Mocker&) = delete;

  // Registers `fn` (a function pointer or a non-virtual member pointer) for
  // mocking. Throws UsageError if the function has no hook at its entry.
  //
  //   mocker.Register(&Config::Load, "Config::Load");
  template <class F, internal::CallConv = internal::FnTraits<F>::kConv>
  typename internal::HandlesOf<F>::Registered Register(
      F fn, const char* name = nullptr, const char* file = __builtin_FILE(),
      int line = __builtin_LINE()) {
    if constexpr (!internal::FnTraits<F>::kSupported) {
      return {};
    } else {
      std::string error;
      const void* code = internal::CodeAddress(fn, nullptr, &error);
      return Registered<F>(RegisterCode<F>(code, name, file, line, error, false));
    }
  }

  // Registers a function by its name in the symbol tables of the loaded
  // modules: one with internal linkage (`static`, an anonymous namespace)
  // that no test can name. `Sig` is its type, as in REGISTER_OVERLOAD;
  // `symbol` is "name" or "file.cpp:name" (README: REGISTER_SYMBOL).
  //
  //   auto parse = mocker.RegisterSymbol<int(const char*)>("parser.cpp:parse_header");
  //   parse.DefaultReturn(0);
  template <class Sig>
  typename internal::HandlesOf<Sig*>::Registered RegisterSymbol(
      const char* symbol, const char* file = __builtin_FILE(),
      int line = __builtin_LINE()) {
    static_assert(std::is_function_v<Sig> && !std::is_same_v<std::add_pointer_t<Sig>, Sig>,
                  "MockItNow: REGISTER_SYMBOL takes the type of a free or static "
                  "function, e.g. int(const char*): a member function's symbol "
                  "needs its object, register it with REGISTER or REGISTER_OVERLOAD");
    if constexpr (!internal::FnTraits<Sig*>::kSupported) {
      return {};
    } else {
      const internal::SignatureInfo sig = internal::MakeSignatureInfo<Sig*>();
      std::string name;
      const void* code = internal::FindSymbol(symbol, sig, file, line, &name);
      return Registered<Sig*>(
          s_->RegisterChecked(code, name.c_str(), sig, file, line, "", false));
    }
  }

  // Registers the implementation that `object`'s dynamic type uses for the
  // virtual member `fn`.
  //
  //   FileStore store;
  //   mocker.RegisterVirtual(store, &FileStore::Save, "FileStore::Save");
  template <class C, class F, internal::CallConv = internal::FnTraits<F>::kConv>
  typename internal::HandlesOf<F>::Registered RegisterVirtual(
      const C& object, F fn, const char* name = nullptr,
      const char* file = __builtin_FILE(), int line = __builtin_LINE()) {
    if constexpr (!internal::FnTraits<F>::kSupported) {
      return {};
    } else {
      std::string error;
      using Cls = typename internal::FnTraits<F>::Class;
      const void* self = static_cast<const void*>(static_cast<const Cls*>(&object));
      const void* code = internal::CodeAddress(fn, self, &error);
      return Registered<F>(RegisterCode<F>(code, name, file, line, error, false));
    }
  }

  // Direct expectation (Google Mock style); registers `fn` if needed.
  //
  //   mocker.Expect(&Config::Load, "Config::Load").With("app.cfg").Return(7);
  template <class F, internal::CallConv = internal::FnTraits<F>::kConv>
  typename internal::HandlesOf<F>::Expectation Expect(F fn, const char* name = nullptr,
                                                      const char* file = __builtin_FILE(),
                                                      int line = __builtin_LINE()) {
    if constexpr (!internal::FnTraits<F>::kSupported) {
      return {};
    } else {
      using E = typename internal::FnTraits<F>::TrampolineT::Expectation;
      internal::Registration* reg = Reuse(fn, name, file, line);
      auto e = std::make_unique<E>(reg);
      E* raw = e.get();
      raw->set_loc({file, line});
      s_->AddDirect(std::move(e), false);
      return *raw;
    }
  }

  // A spy: calls the original and keeps the arguments of every call.
  template <class F, internal::CallConv = internal::FnTraits<F>::kConv>
  typename internal::HandlesOf<F>::Spy MakeSpy(F fn, const char* name = nullptr,
                                               const char* file = __builtin_FILE(),
                                               int line = __builtin_LINE()) {
    if constexpr (!internal::FnTraits<F>::kSupported) {
      return {};
    } else {
      auto& e = Expect(fn, name, file, line);
      e.CallOriginal().AnyNumber();
      e.EnableCapture();
      e.is_spy = true;
      return Spy<F>(&e);
    }
  }

  // Calls made to a registered function (0 if it is not registered).
  template <class F>
  unsigned CallCount(F fn) const {
    std::string error;
    const void* code = internal::CodeAddress(fn, nullptr, &error);
    internal::Registration* reg = s_->Find(code);
    return reg ? reg->calls : 0;
  }

  // Ordered (default): REPLAY must make recorded calls in recorded order.
  void SetOrdered(bool ordered) { s_->ordered = ordered; }
  // By default only the creating thread is intercepted; this extends it to
  // every thread (register everything before other threads start).
  void InterceptAllThreads(bool all);
  // Opt-in (x86-64, PATCHABLE code): functions registered after this patch
  // their pad into a `jmp` to a pre-assembled stub instead of a call to the
  // hook, so a mocked call returns straight to its caller (README: Fast
  // redirect). Same rules and answers as without it.
  void SetFastRedirect(bool fast);
  // A registered function the compiler inlined into a caller is reported at
  // its REGISTER as a warning (stderr); true makes it a usage failure there.
  // Set it before registering.
  void FailOnInlinedCopies(bool fail) { s_->fail_on_inlined_copies = fail; }
  // Verifies now instead of at the end of REPLAY / destruction.
  void Verify() { s_->Verify(); }

  internal::Session& session() { return *s_; }
  static Mocker* Current();

 private:
  template <class F, internal::CallConv = internal::FnTraits<F>::kConv>
  internal::Registration* RegisterCode(const void* code, const char* name,
                                       const char* file, int line,
                                       const std::string& error, bool reuse) {
    return s_->RegisterChecked(code, name, internal::MakeSignatureInfo<F>(), file,
                               line, error, reuse);
  }
  template <class F, internal::CallConv = internal::FnTraits<F>::kConv>
  internal::Registration* Reuse(F fn, const char* name, const char* file, int line) {
    std::string error;
    const void* code = internal::CodeAddress(fn, nullptr, &error);
    return RegisterCode<F>(code, name, file, line, error, true);
  }

  std::unique_ptr<internal::Session> s_;
};

namespace internal {

Mocker& CurrentMocker(const char* what, const char* file, int line);

// EXPECT_RETURN: runs the call in RECORD and returns its handle.
template <class R, class Fn>
TypedCallHandle<R> RecordCall(const char* file, int line, const char* text, Fn&& fn) {
  RecordScopeState* st = BeginRecordScope("EXPECT_RETURN", file, line, text);
  if (!st) return TypedCallHandle<R>(nullptr);
  struct End {
    RecordScopeState* st;
    ~End() { EndRecordScope(st); }
  } end{st};
  try {
    (void)fn();
  } catch (const RecordAbort&) {
  }
  return TypedCallHandle<R>(FinishRecordScope(st, "EXPECT_RETURN"));
}

// EXPECT_THROW with an exception value: records the call, which will throw.
template <class Fn, class X>
CallHandle RecordThrow(const char* file, int line, const char* text, Fn&& fn, X&& ex) {
  RecordScopeState* st = BeginRecordScope("EXPECT_THROW", file, line, text);
  if (!st) return CallHandle(nullptr);
  struct End {
    RecordScopeState* st;
    ~End() { EndRecordScope(st); }
  } end{st};
  try {
    fn();
  } catch (const RecordAbort&) {
  }
  CallHandle h(FinishRecordScope(st, "EXPECT_THROW"));
  if (h.valid()) h.get()->SetThrow(std::make_exception_ptr(std::forward<X>(ex)));
  return h;
}

// EXPECT_THROW(statement, Type): Google Test's meaning.
template <class X, class Fn>
void ExpectThrowType(const char* file, int line, const char* statement,
                     const char* type, Fn&& fn) {
  try {
    fn();
  } catch (const X&) {
    return;
  } catch (...) {
    ReportThrowMismatch(file, line, statement, type, "it throws a different type");
    return;
  }
  ReportThrowMismatch(file, line, statement, type, "it throws nothing");
}

// Distinguishes EXPECT_THROW(call, value) from EXPECT_THROW(statement, Type):
// `(X) + TypeOrValue<...>{}` is a cast of `+TypeOrValue{}` when X is a type
// and a binary + (yielding ValueBox) when X is an expression.
template <class T>
struct ValueBox {
  T value;
};
template <class T>
[[noreturn]] const T& NeverCalled() {
  std::terminate();
}
template <class T>
struct TypeOrValue {
  const T& operator+() const { return NeverCalled<T>(); }
};
template <class V, class T>
ValueBox<std::decay_t<V>> operator+(V&& v, TypeOrValue<T>) {
  return {std::forward<V>(v)};
}
template <class X>
struct IsValueBox : std::false_type {};
template <class T>
struct IsValueBox<ValueBox<T>> : std::true_type {};
template <class T>
T&& ValueOf(ValueBox<T>&& b) {
  return std::move(b.value);
}
template <class T>
const T& ValueOf(const T& t) {
  return t;
}

// MockItNow::Out(value): see Out() below.
template <class U>
class OutSlot : public OutSlotBase {
 public:
  explicit OutSlot(U v) : value_(std::move(v)) {}
  const void* address() const override { return &value_; }
  const std::type_info& type() const override { return typeid(U); }
  std::any value() const override { return std::any(value_); }
  U* get() { return &value_; }

 private:
  U value_;
};

template <class U>
using IsOpaque = std::conjunction<std::disjunction<std::is_class<U>, std::is_union<U>>,
                                  std::negation<IsComplete<U>>>;

template <class T>
class OutArg {
 public:
  explicit OutArg(T v) : value_(std::move(v)) {}
  // An incomplete class U is let through so that Make() can say why it fails.
  template <class U, class = std::enable_if_t<std::disjunction_v<
                         IsOpaque<U>, std::is_constructible<U, const T&>>>>
  operator U*() const {
    return Make<U>();
  }
  template <class U, class = std::enable_if_t<std::disjunction_v<
                         IsOpaque<U>, std::is_constructible<U, const T&>>>>
  operator U&() const {
    return *Make<U>();
  }

 private:
  template <class U>
  U* Make() const {
    static_assert(IsComplete<U>::value,
                  "MockItNow: Out() cannot write a value through a pointer or reference "
                  "to an incomplete type (an opaque handle); a T** parameter can "
                  "receive a T*: Out(handle)");
    if constexpr (IsComplete<U>::value) {
      Session& s = RequireSession("MockItNow::Out()", __FILE__, __LINE__);
      if (!KeepsValue<std::remove_cv_t<U>>(value_))
        s.ReportUsage("MockItNow: MockItNow::Out(): " +
                          LossText<std::remove_cv_t<U>>(value_, "what the parameter receives"),
                      s.phase_loc.file.c_str(), s.phase_loc.line);
      auto slot = std::make_unique<OutSlot<U>>(U(value_));
      U* p = slot->get();
      s.AddOutSlot(std::move(slot));
      return p;
    } else {
      return nullptr;
    }
  }
  T value_;
};

// MockItNow::That(matcher): see That() below. The slot holds the object a
// RECORD argument is converted from; its value is a sentinel where the type
// has one, so that a by-value copy of it is still recognised.
inline unsigned NextThatSerial() {
  static std::atomic<unsigned> serial{0};
  return ++serial;
}
template <class U>
constexpr bool kThatSentinel =
    (std::is_integral_v<U> && !std::is_same_v<U, bool> && sizeof(U) >= 4) ||
    (std::is_enum_v<U> && sizeof(U) >= 4) || std::is_same_v<U, float> ||
    std::is_same_v<U, double> ||
    (std::is_pointer_v<U> && !std::is_function_v<std::remove_pointer_t<U>>) ||
    std::is_same_v<U, std::string>;

template <class U>
class ThatSlot : public OutSlotBase {
 public:
  using Fn = std::function<bool(const U&, std::string*)>;
  ThatSlot(Fn fn, std::string description, bool foreign)
      : fn_(std::move(fn)), description_(std::move(description)), foreign_(foreign) {
    const unsigned serial = NextThatSerial();
    if constexpr (std::is_pointer_v<U> && kThatSentinel<U>) {
      // A pointer to zeroed memory of its own: unique, and harmless if an
      // unregistered function reads through it.
      using P = std::remove_cv_t<std::remove_pointer_t<U>>;
      std::size_t bytes = 16;
      if constexpr (IsComplete<P>::value && !std::is_void_v<P>) bytes += sizeof(P);
      buffer_.resize(bytes / sizeof(std::max_align_t) + 1);  // value-initialised: zero
      value_ = reinterpret_cast<U>(const_cast<unsigned char*>(
          reinterpret_cast<const unsigned char*>(buffer_.data())));
    } else if constexpr (std::is_same_v<U, std::string>) {
      value_ = "\x01MockItNow::That#" + std::to_string(serial);
    } else if constexpr (std::is_floating_point_v<U>) {
      // A quiet NaN whose payload is the serial.
      value_ = std::numeric_limits<U>::quiet_NaN();
      unsigned char b[sizeof(U)];
      std::memcpy(b, &value_, sizeof(U));
      b[0] = static_cast<unsigned char>(serial);
      b[1] = static_cast<unsigned char>(serial >> 8);
      std::memcpy(&value_, b, sizeof(U));
    } else if constexpr (kThatSentinel<U>) {
      // An integer no test writes by accident: a fixed pattern and the serial.
      std::uint64_t bits = 0x7A11C0DE5EED0000ull ^ (std::uint64_t{serial} * 0x9E3779B1u);
      std::memcpy(&value_, &bits, sizeof(U));
    }
  }
  const void* address() const override { return &value_; }
  const std::type_info& type() const override { return typeid(U); }
  std::any value() const override { return {}; }
  bool IsThat() const override { return true; }
  bool Identifies(const void* arg, bool* weak) const override {
    *weak = !kThatSentinel<U>;
    if constexpr (std::is_same_v<U, std::string>)
      return *static_cast<const std::string*>(arg) == value_;
    else if constexpr (kThatSentinel<U>)
      return std::memcmp(arg, &value_, sizeof(U)) == 0;
    else
      return true;
  }
  const void* Matcher() const override { return &fn_; }
  const std::string& Description() const override { return description_; }
  bool Foreign() const override { return foreign_; }
  U* get() { return &value_; }

 private:
  U value_{};
  std::vector<std::max_align_t> buffer_;
  Fn fn_;
  std::string description_;
  bool foreign_;
};

template <class M>
class ThatArg {
 public:
  explicit ThatArg(M m) : m_(std::move(m)) {}
  // A by-value or const-reference parameter of type U (an rvalue reference
  // cannot bind to it).
  template <class U>
  operator U&() const {
    return *Make<std::remove_cv_t<U>>();
  }

 private:
  template <class U>
  U* Make() const {
    static_assert(IsComplete<U>::value && std::is_default_constructible_v<U>,
                  "MockItNow::That() stands for an argument whose type is complete and "
                  "default-constructible; match other arguments with "
                  "MOCKITNOW_EXPECT_CALL(...).With(...)");
    if constexpr (IsComplete<U>::value && std::is_default_constructible_v<U>) {
      static_assert(kBindable<M, U>,
                    "MockItNow::That() takes MockItNow::Any, MockItNow::Matches(fn), "
                    "a predicate on the argument's type, or a Google Mock matcher "
                    "(include <MockItNow/gmock.h>)");
      BoundMatcher<U> b;
      if constexpr (kBindable<M, U>) b = BindMatcher<U>(m_);
      Session& s = RequireSession("MockItNow::That()", __FILE__, __LINE__);
      if (s.phase != Phase::kRecord)
        throw UsageError(
            "MockItNow: MockItNow::That() outside RECORD: it stands for an argument "
            "of a recorded call; outside RECORD match arguments with "
            "MOCKITNOW_EXPECT_CALL(...).With(...)");
      auto slot = std::make_unique<ThatSlot<U>>(std::move(b.fn), std::move(b.description),
                                                b.foreign);
      U* p = slot->get();
      s.AddOutSlot(std::move(slot));
      return p;
    } else {
      return nullptr;
    }
  }
  M m_;
};

}  // namespace internal

// In a RECORD call, stands for an argument that is matched rather than
// compared: a Google Mock matcher (with <MockItNow/gmock.h>), a predicate on
// the argument's type, MockItNow::Matches(fn, "description") or
// MockItNow::Any. A reference parameter is recognised by address, a
// by-value one by a sentinel value (integers of 4 bytes or more, float,
// double, pointers, std::string); a bool, a small integer or a class taken
// by value only when no other parameter of the call has its type.
//
//   RECORD { EXPECT_RETURN(Load(MockItNow::That(testing::EndsWith(".cfg"))), true); }
template <class M>
internal::ThatArg<internal::Decay<M>> That(M&& matcher) {
  return internal::ThatArg<internal::Decay<M>>(std::forward<M>(matcher));
}

// In a RECORD call, stands for an out-parameter that REPLAY fills in.
//
//   RECORD { EXPECT_RETURN(screen.GetSize(MockItNow::Out(640), MockItNow::Out(480)), true); }
template <class T>
internal::OutArg<internal::Decay<T>> Out(T&& value) {
  return internal::OutArg<internal::Decay<T>>(std::forward<T>(value));
}

}  // namespace MockItNow

#endif  // MOCKITNOW_MOCKER_H_
