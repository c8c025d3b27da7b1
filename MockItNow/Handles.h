// The handles set-up code holds: CallHandle (what RECORD and EXPECT_RETURN
// return), Registered (what REGISTER returns: default actions) and Spy
// (a function that runs for real and keeps its calls' arguments).
#ifndef MOCKITNOW_HANDLES_H_
#define MOCKITNOW_HANDLES_H_

#include <any>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "MockItNow/Overload.h"
#include "MockItNow/Reporter.h"
#include "MockItNow/internal/core.h"
#include "MockItNow/internal/typed.h"
#include "MockItNow/internal/verbs.h"

namespace MockItNow {

using internal::TypeTag;

// Settings on one expectation, whatever its signature (what RECORD returns).
//
//   EXPECT_RETURN(db.Query("users", nullptr), 3).IgnoreArg(1).Times(2);
class CallHandle : public internal::CommonVerbs<CallHandle> {
 public:
  explicit CallHandle(internal::ExpectationBase* e) : e_(e) {}

  // Accept any value for argument `index` (0-based, `this` not counted).
  CallHandle& IgnoreArg(std::size_t index) {
    if (Edit()) e_->IgnoreArg(index);
    return *this;
  }
  CallHandle& IgnoreArgs() {
    if (Edit()) e_->IgnoreArgs();
    return *this;
  }
  // Match argument `index` with a predicate taking the argument's type.
  template <class F>
  CallHandle& MatchArg(std::size_t index, F predicate,
                       std::string description = "<predicate>") {
    if (Edit()) e_->MatchArgErased(index, internal::ErasePredicate(std::move(predicate),
                                                               std::move(description)));
    return *this;
  }
  // Write `value` through out-parameter `index` (pointer or non-const
  // reference) when the call is replayed; that argument is then not matched.
  template <class V>
  CallHandle& SetOut(std::size_t index, V value) {
    if (Edit()) e_->SetOutErased(index, std::any(internal::Decay<V>(std::move(value))));
    return *this;
  }
  // The direct API's spelling of SetOut (EXPECT_CALL(...).SetArg<1>(v)).
  template <std::size_t I, class V>
  CallHandle& SetArg(V value) {
    return SetOut(I, std::move(value));
  }
  // Return `value` (checked against the function's return type).
  template <class V>
  CallHandle& Return(V value) {
    if (Edit()) e_->SetReturnErased(std::any(internal::Decay<V>(std::move(value))));
    return *this;
  }
  // Throw, CallOriginal, Times, AtLeast, AtMost, AnyNumber: internal/verbs.h.

  bool valid() const { return e_ != nullptr; }
  internal::ExpectationBase* get() const { return e_; }
  internal::ExpectationBase* VerbTarget() const { return Edit(); }

 protected:
  // The expectation, about to change: a handle kept past its RECORD block
  // may change it while the replay runs, and what the thunks answer in
  // place for it must be taken back first.
  internal::ExpectationBase* Edit() const {
    if (e_) internal::ExpectationEdited(e_);
    return e_;
  }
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
      if (!Edit()) return *this;
      const std::string loss = internal::LossOf<internal::Decay<R>>(
          value, "the return type of " + e_->reg()->name);
      if (!loss.empty()) {
        e_->ReportUsage("EXPECT_RETURN: " + loss);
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
    return static_cast<E&>(internal::DefaultBehaviour(
        reg_, [](internal::Registration* reg) -> std::unique_ptr<internal::ExpectationBase> {
          return std::make_unique<E>(reg);
        }));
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

}  // namespace MockItNow

#endif  // MOCKITNOW_HANDLES_H_
