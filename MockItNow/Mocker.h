// MockItNow::Mocker: one test's mocking session. The handles it returns are
// in Handles.h, what a RECORD call takes in place of an argument in
// RecordArgs.h, overload selection in Overload.h.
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

#include "MockItNow/Handles.h"
#include "MockItNow/Overload.h"
#include "MockItNow/RecordArgs.h"
#include "MockItNow/Reporter.h"
#include "MockItNow/internal/core.h"
#include "MockItNow/internal/typed.h"

namespace MockItNow {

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
      internal::Registration* reg = RegistrationFor(fn, name, file, line);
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
  void SetOrdered(bool ordered) { s_->SetOrdered(ordered); }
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
  void FailOnInlinedCopies(bool fail) { s_->SetFailOnInlinedCopies(fail); }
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
  internal::Registration* RegistrationFor(F fn, const char* name, const char* file, int line) {
    std::string error;
    const void* code = internal::CodeAddress(fn, nullptr, &error);
    return RegisterCode<F>(code, name, file, line, error, true);
  }

  std::unique_ptr<internal::Session> s_;
};

namespace internal {

Mocker& CurrentMocker(const char* what, const char* file, int line);

// EXPECT_RETURN: runs the call in RECORD and returns its handle. R comes
// from the macro's lambda, not from decltype(call): a lambda written inside
// the call (a predicate given to That) may not appear in decltype in C++17.
template <class Fn, class R = std::invoke_result_t<Fn&>>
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

}  // namespace internal

}  // namespace MockItNow

#endif  // MOCKITNOW_MOCKER_H_
