// What an expected call does: the action half of an expectation (Return,
// Throw, Invoke, CallOriginal, out-parameters, how many calls), on top of
// the matching half in expectation_args.h, and what a call without an
// answer returns.
// Users must not use this header directly.
#ifndef MOCKITNOW_INTERNAL_EXPECTATION_H_
#define MOCKITNOW_INTERNAL_EXPECTATION_H_

#include <any>
#include <cstdint>
#include <exception>
#include <functional>
#include <string>
#include <tuple>
#include <type_traits>
#include <typeinfo>
#include <utility>
#include <vector>

#include "MockItNow/internal/core.h"
#include "MockItNow/internal/expectation_args.h"
#include "MockItNow/internal/fn_traits.h"
#include "MockItNow/internal/return_value.h"
#include "MockItNow/internal/values.h"
#include "MockItNow/internal/verbs.h"

namespace MockItNow {
namespace internal {

// An expectation for one signature. IsMember: the first parameter is
// `this`. C: the calling convention (call-through calls the body with it).
template <CallConv C, bool IsMember, class R, class... P>
class TypedExpectation
    : public ArgsExpectation<TypedExpectation<C, IsMember, R, P...>, IsMember, P...>,
      public CommonVerbs<TypedExpectation<C, IsMember, R, P...>> {
  using Base = ArgsExpectation<TypedExpectation, IsMember, P...>;
  using Base::capture_;
  using Base::captured_;
  using Base::matchers_;
  using Base::Usage;
  using ExpectationBase::action_;
  using ExpectationBase::loc_;
  using ExpectationBase::reg_;
  using ExpectationBase::throw_;

 public:
  using typename Base::ArgsRef;
  using Base::kArity;
  using Base::kCount;
  using Base::kThisSlot;
  template <std::size_t I>
  using Param = typename Base::template Param<I>;

  explicit TypedExpectation(Registration* reg) : Base(reg) {}

  // ----- direct API; With, MatchArg and OnObject are in ArgsExpectation -----

  template <class V>
  TypedExpectation& Return(V&& v) {
    static_assert(!std::is_void_v<R>, "MockItNow: Return() on a void function");
    if constexpr (!std::is_void_v<R>) {
      CheckReturnable<R, V>();
      const std::string loss = LossOf<Decay<R>>(v, Cat({"the return type of ", reg_->name}));
      if (!loss.empty()) {
        Usage(Cat({"Return(): ", loss}));
        return *this;
      }
      if constexpr (Returnable<R, V>()) ret_.Set(std::forward<V>(v));
      action_ = ActionKind::kReturn;
    }
    return *this;
  }
  template <class F>
  TypedExpectation& Invoke(F fn) {
    if constexpr (std::is_invocable_v<F&, std::remove_reference_t<P>&...>) {
      invoke_ = [fn](ArgsRef& a) mutable -> R {
        return std::apply([&](auto&... x) -> R { return fn(x...); }, a);
      };
    } else {
      static_assert(IsMember, "MockItNow: Invoke() callable does not accept the arguments");
      invoke_ = [fn](ArgsRef& a) mutable -> R {
        return std::apply(
            [&](auto&, auto&... x) -> R { return fn(x...); }, a);
      };
    }
    action_ = ActionKind::kInvoke;
    return *this;
  }
  // Writes `v` through out-parameter I (a pointer or non-const reference).
  template <std::size_t I, class V>
  TypedExpectation& SetArg(V v) {
    if constexpr (kOutPointer<Param<I>> || kOutReference<Param<I>>) {
      using U = std::remove_cv_t<OutPointee<Param<I>>>;
      const std::string i = std::to_string(I);
      const std::string loss =
          LossOf<U>(v, Cat({"what argument ", i, " of ", reg_->name, " receives"}));
      if (!loss.empty()) {
        Usage(Cat({"SetArg<", i, ">: ", loss}));
        return *this;
      }
    }
    AddOut<I>(std::move(v));
    return *this;
  }
  // Throw, CallOriginal, Times, AtLeast, AtMost, AnyNumber: internal/verbs.h,
  // shared with the record handle.
  ExpectationBase* VerbTarget() { return this; }

  // ----- ExpectationBase: actions -----
  void SetOutErased(std::size_t index, const std::any& value) override {
    if (!this->CheckIndex(index, "SetOut")) return;
    const std::string i = std::to_string(index);
    ForIndex<kArity>(index, [&](auto I) {
      using T = Param<I>;
      if constexpr ((kOutPointer<T> || kOutReference<T>) &&
                    !IsComplete<OutPointee<T>>::value) {
        const std::string pointee = TypeName<OutPointee<T>>();
        this->Usage(Cat({"SetOut(", i, "): argument ", i, " of ", this->reg_->name,
                         " points to ", pointee,
                         ", an incomplete type: no value of it can be written (a pointer to "
                         "pointer, ",
                         pointee, "**, can receive a pointer)"}));
      } else if constexpr (kOutPointer<T> || kOutReference<T>) {
        using V = std::remove_cv_t<OutPointee<T>>;
        if constexpr (std::is_copy_constructible_v<V> && std::is_copy_assignable_v<V>) {
          std::string loss;
          if (ConvertErased<V>(value, Cat({"what argument ", i, " of ", this->reg_->name,
                                           " receives"}),
                               &loss, [&](const V& v) { AddOut<I>(v); }))
            return;
          if (!loss.empty()) {
            this->Usage(Cat({"SetOut(", i, "): ", loss}));
            return;
          }
        }
        this->Usage(Cat({"SetOut(", i, "): the value has type ",
                         Prettify(Demangle(value.type().name())), " but argument ", i, " of ",
                         this->reg_->name, " receives ", Prettify(Demangle(typeid(V).name()))}));
      } else {
        this->Usage(Cat({"SetOut(", i, "): argument ", i, " of ", this->reg_->name,
                         " has type ", TypeName<T>(),
                         ", not a pointer or reference to non-const: nothing can be written "
                         "through it"}));
      }
    });
  }
  void SetReturnErased(const std::any& value) override {
    if constexpr (std::is_void_v<R>) {
      Usage(Cat({"Return(): ", reg_->name, " returns void"}));
    } else {
      using S = Decay<R>;
      if constexpr (kCopyable<S>) {
        std::string loss;
        if (ConvertErased<S>(value, Cat({"the return type of ", reg_->name}), &loss,
                             [&](const S& v) { SetReturnCopy(v); }))
          return;
        if (!loss.empty()) {
          Usage(Cat({"Return(): ", loss}));
          return;
        }
      }
      Usage(Cat({"Return(): the value has type ", Prettify(Demangle(value.type().name())),
                 " but ", reg_->name, " returns ", DeclaredTypeName<R>()}));
    }
  }
  const std::type_info& ReturnType() const override { return typeid(TypeTag<R>); }
  void* ReturnHolder() override {
    action_ = ActionKind::kReturn;
    return &ret_;
  }

  bool ConstantCallOf(ExpectationBase::ConstantCall* call) const override {
    if constexpr (C != CallConv::kDefault) {
      (void)call;
      return false;
    } else {
      if (!outs_.empty() || capture_ || !this->ConstantArgs(call)) return false;
      if (action_ == ActionKind::kReturn) return ConstantAnswer(&call->bits);
      if (action_ != ActionKind::kNone) return false;
      // Nothing to return: Unanswered() returns nothing, or R{}.
      call->bits = 0;
      if constexpr (std::is_void_v<R>) {
        return true;
      } else if constexpr (!std::is_reference_v<R> &&
                           (std::is_integral_v<Decay<R>> || std::is_enum_v<Decay<R>> ||
                            std::is_pointer_v<Decay<R>>)) {
        return sizeof(Decay<R>) <= sizeof(std::uint64_t);
      } else {
        return false;
      }
    }
  }
  bool ConstantAnswer(std::uint64_t* bits) const override {
    if (action_ != ActionKind::kReturn || !outs_.empty() || capture_) return false;
    using S = Decay<R>;
    if constexpr (std::is_void_v<R>) {
      (void)bits;
      return false;
    } else if constexpr (std::is_reference_v<R>) {
      if (!ret_.ptr) return false;
      *bits = reinterpret_cast<std::uintptr_t>(ret_.ptr);
      return true;
    } else if constexpr ((std::is_integral_v<S> || std::is_enum_v<S> ||
                          std::is_pointer_v<S>) && sizeof(S) <= sizeof(std::uint64_t)) {
      if (!ret_.value) return false;
      const S& v = *ret_.value;
      if constexpr (std::is_pointer_v<S>) {
        *bits = reinterpret_cast<std::uintptr_t>(v);
      } else if constexpr (std::is_enum_v<S>) {
        *bits = Widen(static_cast<std::underlying_type_t<S>>(v));
      } else {
        *bits = Widen(v);
      }
      return true;
    } else {
      (void)bits;
      return false;
    }
  }

  // ----- used by the trampoline -----

  R Perform(ArgsRef& args) {
    for (auto& out : outs_) out(args);
    if (capture_) this->CaptureForSpy(args, std::make_index_sequence<kCount>{});
    switch (action_) {
      case ActionKind::kThrow:
        std::rethrow_exception(throw_);
      case ActionKind::kInvoke:
        return invoke_(args);
      case ActionKind::kCallOriginal:
        return CallThrough(reg_, args);
      case ActionKind::kReturn:
        if constexpr (!std::is_void_v<R>) return TakeReturn();
        return Unanswered(reg_, &args);
      case ActionKind::kNone:
        break;
    }
    // An expectation that says nothing to return: with the arguments at
    // hand, Unanswered() can run the real function where no value can be made.
    return Unanswered(reg_, &args);
  }

  // ----- backends whose hook cannot read the arguments -----

  bool RunsOriginal() const { return action_ == ActionKind::kCallOriginal; }
  // Whether PerformWithoutArgs() has an answer of its own; if not it falls
  // back on Unanswered(), which needs a value it can make up.
  bool AnswersWithoutArgs() const {
    return action_ == ActionKind::kReturn || action_ == ActionKind::kThrow ||
           (action_ == ActionKind::kInvoke && kCount == 0);
  }
  // Whether Unanswered() can make up a value of the return type.
  static constexpr bool kCanMakeUpResult =
      std::is_void_v<R> || (!std::is_reference_v<R> && std::is_default_constructible_v<R>);
  static std::string NoValueMessage(const Registration* reg) {
    return Cat({"MockItNow: no return value is set for ", reg->name, ", which returns ",
                DeclaredTypeName<R>(),
                " (a reference or a type without a default constructor): use "
                "EXPECT_RETURN(call, value) or Return(value)"});
  }
  // Spies count the call; their arguments stay empty ("not captured").
  void CountWithoutArgs() {
    if (capture_) captured_.emplace_back();
  }
  R PerformWithoutArgs() {
    if (!outs_.empty()) {
      Usage(Cat({"writing out-parameters of ", reg_->name, " ", NoArgsReason(reg_),
                 "; nothing was written"}));
    }
    CountWithoutArgs();
    switch (action_) {
      case ActionKind::kThrow:
        std::rethrow_exception(throw_);
      case ActionKind::kInvoke:
        if constexpr (kCount == 0) {
          ArgsRef none;
          return invoke_(none);
        } else {
          Usage(Cat({"Invoke() on ", reg_->name, " ", NoArgsReason(reg_),
                     "; the callable was not run"}));
          return Unanswered(reg_);
        }
      case ActionKind::kReturn:
        if constexpr (!std::is_void_v<R>) return TakeReturn();
        return Unanswered(reg_);
      case ActionKind::kCallOriginal:  // decided in the hook; not reached
      case ActionKind::kNone:
        break;
    }
    return Unanswered(reg_);
  }

  static R CallThrough(Registration* reg, ArgsRef& args) {
    using Fn = typename ConvFn<C, R, P...>::type;
    Fn body = reinterpret_cast<Fn>(const_cast<unsigned char*>(reg->site));
    UnguardScope unguard;
    RunningScope running(reg);
    // A hook inside the body (site == entry) would take this call again.
    if (reg->site == reg->entry) ThisThread().bypass = reg->entry;
    return std::apply([&](auto&... a) -> R { return body(static_cast<P&&>(a)...); },
                      args);
  }

  // What a call returns when nothing says what to return. Where no value
  // can be made up (a reference, a type without a default constructor), the
  // real function runs, and the failure says so: throwing instead would end
  // the program when the call is made from a destructor or a noexcept
  // function. A backend that cannot read the arguments (`args` null) has
  // nothing to call the real function with: its hook asks kCanMakeUpResult and
  // AnswersWithoutArgs() first and lets the body run (the instrument-functions backend's Decide),
  // so the throw below is never reached from it.
  static R Unanswered(Registration* reg, ArgsRef* args = nullptr) {
    if constexpr (std::is_void_v<R>) {
      (void)reg;
      (void)args;
      return;
    } else if constexpr (kCanMakeUpResult) {
      (void)reg;
      (void)args;
      return R{};
    } else {
      std::string msg = NoValueMessage(reg);
      if (args) {
        reg->session->ReportUsage(Cat({msg, "; the real function ran instead"}),
                                  reg->loc.file.c_str(), reg->loc.line);
        return CallThrough(reg, *args);
      }
      reg->session->ReportUsage(msg, reg->loc.file.c_str(), reg->loc.line);
      throw UnexpectedCallError(msg);
    }
  }

  // The value a RECORD call hands back to the test code.
  static R RecordResult(Registration* reg) {
    if constexpr (std::is_void_v<R>) {
      (void)reg;
      return;
    } else if constexpr (!std::is_reference_v<R> && std::is_default_constructible_v<R>) {
      (void)reg;
      return R{};
    } else {
      throw RecordAbort(Cat({"MockItNow: ", reg->name, " returns ", DeclaredTypeName<R>(),
                             ", which a RECORD call cannot make up: record it with "
                             "EXPECT_RETURN(call, value)"}));
    }
  }

 private:
  template <class V>
  void SetReturnCopy(const V& v) {
    if constexpr (std::is_reference_v<R>) {
      // v is a temporary of the caller (a std::any, a converted copy): a
      // returned reference must point into a copy this expectation owns.
      ret_.Set(Decay<R>(v));
      action_ = ActionKind::kReturn;
    } else if constexpr (!std::is_void_v<R>) {
      ret_.Set(v);
      action_ = ActionKind::kReturn;
    }
  }

  // Sign- or zero-extended to 64 bits, as gcc and clang leave a returned
  // integer in rax: a caller may rely on the extension.
  template <class I>
  static std::uint64_t Widen(I v) {
    if constexpr (std::is_signed_v<I>)
      return static_cast<std::uint64_t>(static_cast<std::int64_t>(v));
    else
      return static_cast<std::uint64_t>(v);
  }

  template <class Rr = R>
  std::enable_if_t<!std::is_void_v<Rr>, Rr> TakeReturn() {
    if constexpr (std::is_reference_v<R>) {
      return static_cast<R>(*ret_.ptr);
    } else if constexpr (std::is_copy_constructible_v<Decay<R>>) {
      return *ret_.value;
    } else {
      if (ret_.taken) {
        std::string msg = "MockItNow: the move-only value recorded for " + reg_->name +
                          " was already returned once; give each call its own "
                          "value (record the call again) or use Invoke()";
        reg_->session->ReportUsage(msg, loc_.file.c_str(), loc_.line);
        throw UnexpectedCallError(msg);
      }
      ret_.taken = true;
      return std::move(*ret_.value);
    }
  }

  template <std::size_t I, class V>
  void AddOut(V v) {
    using T = Param<I>;
    static_assert(kOutPointer<T> || kOutReference<T>,
                  "MockItNow: SetArg<I>: argument I is not a pointer or reference "
                  "to non-const");
    static_assert(!(kOutPointer<T> || kOutReference<T>) || IsComplete<OutPointee<T>>::value,
                  "MockItNow: SetArg<I>: argument I points to an incomplete type, so "
                  "no value of it can be written (a T** parameter can receive a T*)");
    if constexpr ((kOutPointer<T> || kOutReference<T>) && IsComplete<OutPointee<T>>::value) {
      std::get<I + kThisSlot>(matchers_).SetAny();  // an out-argument is not matched
      Registration* reg = reg_;
      std::size_t index = I;
      outs_.push_back([v = std::move(v), reg, index, this](ArgsRef& a) {
        if constexpr (kOutPointer<T>) {
          auto* p = std::get<I + kThisSlot>(a);
          if (!p) {
            reg->session->ReportUsage(
                Cat({"MockItNow: out-parameter ", std::to_string(index), " of ", reg->name,
                     " is null in this call; nothing was written"}),
                loc_.file.c_str(), loc_.line);
            return;
          }
          *p = v;
        } else {
          (void)reg;  // only the pointer case reports a null
          (void)index;
          (void)this;
          std::get<I + kThisSlot>(a) = v;
        }
      });
    }
  }

  std::vector<std::function<void(ArgsRef&)>> outs_;
  std::function<R(ArgsRef&)> invoke_;
  internal::ReturnHolder<R> ret_;
};

}  // namespace internal
}  // namespace MockItNow

#endif  // MOCKITNOW_INTERNAL_EXPECTATION_H_
