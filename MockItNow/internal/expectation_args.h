// The matching half of an expectation: one matcher per parameter, what a
// RECORD call captures (values, MockItNow::That(), MockItNow::Out()), how a
// call's arguments are compared and printed, and what a spy keeps.
// TypedExpectation (expectation.h) adds what a call does.
// Users must not use this header directly.
#ifndef MOCKITNOW_INTERNAL_EXPECTATION_ARGS_H_
#define MOCKITNOW_INTERNAL_EXPECTATION_ARGS_H_

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <tuple>
#include <type_traits>
#include <typeinfo>
#include <utility>
#include <vector>

#include "MockItNow/Matchers.h"
#include "MockItNow/internal/arg_matcher.h"
#include "MockItNow/internal/core.h"
#include "MockItNow/internal/values.h"

namespace MockItNow {
namespace internal {

// Self: the expectation class (CRTP), so that the fluent verbs return it.
// IsMember: the first parameter is `this`.
template <class Self, bool IsMember, class... P>
class ArgsExpectation : public ExpectationBase {
 public:
  using ArgsRef = std::tuple<std::remove_reference_t<P>&...>;
  // How many leading parameters are the object (`this`): 1 or 0.
  static constexpr std::size_t kThisSlot = IsMember ? 1 : 0;
  static constexpr std::size_t kCount = sizeof...(P);
  static constexpr std::size_t kArity = kCount - kThisSlot;
  static constexpr std::size_t kThisIndex = ~std::size_t{0};  // names `this`
  template <std::size_t I>
  using Param = std::tuple_element_t<I + kThisSlot, std::tuple<P...>>;

  explicit ArgsExpectation(Registration* reg) : ExpectationBase(reg) {}

  // Sets one matcher per argument: a value, MockItNow::Any, or Matches(fn).
  template <class... Ms>
  Self& With(Ms&&... ms) {
    static_assert(sizeof...(Ms) == kArity,
                  "MockItNow: With() needs exactly one matcher per argument");
    WithImpl(std::index_sequence_for<Ms...>{}, std::forward<Ms>(ms)...);
    return self();
  }
  // Matches argument `index` (0-based, `this` not counted) with a predicate
  // on its type or another library's matcher; the type is known here, so a
  // polymorphic Google Mock matcher (MockItNow/gmock.h) is taken as it is:
  //   MOCKITNOW_EXPECT_CALL(Store::Put).MatchArg(1, testing::Pointee(7));
  template <class Mm>
  Self& MatchArg(std::size_t index, Mm m, std::string description = "<predicate>") {
    if (!CheckIndex(index, "MatchArg")) return self();
    ForIndex<kArity>(index, [&](auto I) {
      using D = Decay<Param<I>>;
      auto& matcher = std::get<I + kThisSlot>(matchers_);
      (void)matcher;
      if constexpr (kBindable<Mm, D>) {
        matcher.SetBound(BindMatcher<D>(m, description));
      } else {
        const std::string i = std::to_string(index);
        Usage(Cat({"MatchArg(", i, "): argument ", i, " of ", reg_->name, " is ",
                   TypeName<D>(), ", which the matcher or predicate given (",
                   Prettify(Demangle(typeid(Mm).name())), ") cannot take"}));
      }
    });
    return self();
  }
  // Only calls on this object match (members).
  Self& OnObject(const void* object) {
    static_assert(IsMember, "MockItNow: OnObject() is for member functions");
    if constexpr (IsMember) {
      using This = std::tuple_element_t<0, std::tuple<P...>>;
      std::get<0>(matchers_).SetValue(static_cast<This>(const_cast<void*>(object)));
    }
    return self();
  }

  // ----- spy results -----
  using Captured = std::tuple<Storage<Decay<P>>...>;
  void EnableCapture() { capture_ = true; }
  const std::vector<Captured>& captured() const { return captured_; }

  // ----- ExpectationBase: matching -----
  bool Matches(const void* args, std::string* why) const override {
    if (!args) return MatchesWithoutArgs(why, std::make_index_sequence<kCount>{});
    const ArgsRef& a = *static_cast<const ArgsRef*>(args);
    return MatchImpl(a, why, std::make_index_sequence<kCount>{});
  }
  std::string DescribeExpected() const override {
    std::string s = "(";
    DescribeImpl(s, std::make_index_sequence<kCount>{});
    s += ")";
    if constexpr (IsMember) {
      const std::string object = std::get<0>(matchers_).Describe();
      if (object != "_") s = Cat({s, " on object ", object});
    }
    return s;
  }
  void IgnoreArg(std::size_t index) override {
    if (!CheckIndex(index, "IgnoreArg")) return;
    ForIndex<kArity>(index, [&](auto I) { std::get<I + kThisSlot>(matchers_).SetAny(); });
  }
  void IgnoreArgs() override {
    std::apply([](auto&... m) { (m.SetAny(), ...); }, matchers_);
  }
  void MatchArgErased(std::size_t index, ErasedPredicate pred) override {
    if (!CheckIndex(index, "MatchArg")) return;
    ForIndex<kArity>(index, [&](auto I) {
      using D = Decay<Param<I>>;
      if constexpr (!IsComplete<D>::value) {
        const std::string i = std::to_string(index);
        Usage(Cat({"MatchArg(", i, "): argument ", i, " of ", reg_->name, " refers to ",
                   TypeName<D>(),
                   ", an incomplete type: match it with "
                   "MOCKITNOW_EXPECT_CALL(...).With(MockItNow::Matches(predicate))"}));
        return;
      } else if (*pred.type != typeid(D)) {
        const std::string i = std::to_string(index);
        Usage(Cat({"MatchArg(", i, "): the predicate takes ",
                   Prettify(Demangle(pred.type->name())), " but argument ", i, " of ",
                   reg_->name, " is ", Prettify(Demangle(typeid(D).name()))}));
        return;
      }
      auto fn = pred.fn;
      std::get<I + kThisSlot>(matchers_).SetBound(
          {[fn](const D& v, std::string* why) { return fn(&v, why); }, pred.description,
           pred.foreign});
    });
  }

  // ----- used by the trampoline -----

  // RECORD: every argument becomes the expected value; MockItNow::Out slots
  // become out-parameters.
  void CaptureRecorded(ArgsRef& args, Session* s) {
    CaptureImpl(args, s, std::make_index_sequence<kArity>{});
    bool that = false;
    if (s->DropUntakenOutSlots(&that)) {
      if (that)
        Usage(Cat({"MockItNow::That() was given to a call before ", reg_->name,
                   " that was not recorded (a function that is not registered), or to a "
                   "parameter it cannot stand for (an rvalue reference): That(matcher) "
                   "stands for an argument of a recorded call"}));
      else
        Usage(Cat({"MockItNow::Out() was given to a parameter of ", reg_->name,
                   " taken by value (or to a call before it that was not recorded); Out() "
                   "stands for an out-parameter, a pointer or non-const reference the "
                   "call writes through: pass the value itself to expect it"}));
    }
  }

  static std::string PrintArgs(const void* args) {
    if (!args) return kArity == 0 ? "()" : "(arguments not read by this backend)";
    const ArgsRef& a = *static_cast<const ArgsRef*>(args);
    std::string s = "(";
    PrintImpl(a, s, std::make_index_sequence<kArity>{});
    return s + ")";
  }

  // RECORD: the arguments were not read, so they match nothing until the
  // test says IgnoreArg(s).
  void MarkArgsUnknown() { MarkImpl(std::make_index_sequence<kArity>{}); }

 protected:
  // ConstantCallOf's half: every parameter (`this` first) compared in its
  // integer register. A reference parameter is matched by the referenced
  // value, not the address the register holds: never.
  bool ConstantArgs(ExpectationBase::ConstantCall* call) const {
    if constexpr (kCount > ExpectationBase::ConstantCall::kArgs ||
                  (std::is_reference_v<P> || ...)) {
      (void)call;
      return false;
    } else {
      return ConstantArgsImpl(call, std::make_index_sequence<kCount>{});
    }
  }
  template <std::size_t... Is>
  bool ConstantArgsImpl(ExpectationBase::ConstantCall* call, std::index_sequence<Is...>) const {
    (void)call;
    return (std::get<Is>(matchers_).RegisterCompare(&call->value[Is], &call->mask[Is]) && ...);
  }
  Self& self() { return static_cast<Self&>(*this); }
  void Usage(const std::string& msg) { ReportUsage(msg); }
  bool CheckIndex(std::size_t index, const char* what) {
    if (index < kArity) return true;
    Usage(Cat({what, "(", std::to_string(index), "): ", reg_->name, " has ",
               std::to_string(kArity), " argument(s), numbered from 0"}));
    return false;
  }

  template <class... Ms, std::size_t... Is>
  void WithImpl(std::index_sequence<Is...>, Ms&&... ms) {
    (SetMatcher<Is>(std::forward<Ms>(ms)), ...);
  }
  template <std::size_t I, class Mm>
  void SetMatcher(Mm&& m) {
    using D = Decay<Param<I>>;
    auto& matcher = std::get<I + kThisSlot>(matchers_);
    if constexpr (std::is_same_v<Decay<Mm>, AnyArg>) {
      matcher.SetAny();
    } else if constexpr (IsPredicateArg<Decay<Mm>>::value ||
                         ForeignMatcher<Decay<Mm>, D>::value) {
      // A plain callable is a value here (a function-pointer argument).
      matcher.SetBound(BindMatcher<D>(m));
    } else {
      static_assert(std::is_constructible_v<D, Mm&&>,
                    "MockItNow: With() takes, for each argument, a value of its type, "
                    "MockItNow::Any, MockItNow::Matches(predicate), or a Google Mock "
                    "matcher (include <MockItNow/gmock.h> for those)");
      if constexpr (std::is_constructible_v<D, Mm&&>)
        matcher.SetValue(D(std::forward<Mm>(m)));
    }
  }
  template <std::size_t... Is>
  bool MatchImpl(const ArgsRef& a, std::string* why, std::index_sequence<Is...>) const {
    (void)a;
    (void)why;
    bool ok = true;
    // Stop at the first mismatch so `why` names it.
    ((ok = ok && std::get<Is>(matchers_).Matches(
                     std::get<Is>(a), Is >= kThisSlot ? Is - kThisSlot : kThisIndex, reg_, why)),
     ...);
    return ok;
  }
  template <std::size_t... Is>
  bool MatchesWithoutArgs(std::string* why, std::index_sequence<Is...>) const {
    (void)why;
    bool ok = true;  // stop at the first argument that must be matched
    ((ok = ok && std::get<Is>(matchers_).MatchesUnread(
                     Is >= kThisSlot ? Is - kThisSlot : kThisIndex, reg_, why)),
     ...);
    return ok;
  }
  template <std::size_t... Is>
  void MarkImpl(std::index_sequence<Is...>) {
    (std::get<Is + kThisSlot>(matchers_).SetUnknown(), ...);
  }
  template <std::size_t... Is>
  void DescribeImpl(std::string& s, std::index_sequence<Is...>) const {
    bool first = true;
    ((Is >= kThisSlot ? (s += first ? "" : ", ", first = false,
                     s += std::get<Is>(matchers_).Describe(), 0)
                  : 0),
     ...);
  }
  template <std::size_t... Is>
  static void PrintImpl(const ArgsRef& a, std::string& s, std::index_sequence<Is...>) {
    ((s += (Is ? ", " : ""), s += PrintValue(std::get<Is + kThisSlot>(a))), ...);
  }
  template <std::size_t... Is>
  void CaptureImpl(ArgsRef& a, Session* s, std::index_sequence<Is...>) {
    (void)a;
    (void)s;
    (CaptureOne<Is>(std::get<Is + kThisSlot>(a), s), ...);
  }
  // How many parameters are taken by value with the decayed type D: a
  // MockItNow::That() of a type without a sentinel value (bool, a class) can
  // only be told by its type when it is the only one.
  template <class D, std::size_t... Is>
  static constexpr std::size_t ByValueOfType(std::index_sequence<Is...>) {
    return ((!std::is_reference_v<Param<Is>> && std::is_same_v<Decay<Param<Is>>, D>) +
            ... + 0);
  }
  // MockItNow::That(matcher) given as this argument: the argument is matched.
  template <std::size_t I, class A>
  bool CaptureThat(A& arg, Session* s) {
    using T = Param<I>;
    using D = Decay<T>;
    if constexpr (!IsComplete<D>::value) {
      return false;  // That() takes complete types only (static_assert there)
    } else {
      return CaptureThatOf<I, D>(arg, s);
    }
  }
  template <std::size_t I, class D, class A>
  bool CaptureThatOf(A& arg, Session* s) {
    using T = Param<I>;
    const OutSlotBase* slot = nullptr;
    if constexpr (std::is_reference_v<T>) {
      slot = s->FindThatSlot(static_cast<const void*>(std::addressof(arg)), typeid(D));
    } else {
      constexpr bool kAlone = ByValueOfType<D>(std::make_index_sequence<kArity>{}) == 1;
      bool ambiguous = false;
      slot = s->FindThatByValue(static_cast<const void*>(std::addressof(arg)), typeid(D),
                                kAlone, &ambiguous);
      if (ambiguous) {
        Usage(Cat({"MockItNow::That() was given to one of several parameters of ",
                   reg_->name, " taken by value as ", TypeName<D>(),
                   ", and which one cannot be told (a value of that type cannot be "
                   "marked): match them with MOCKITNOW_EXPECT_CALL(...).With(...) or "
                   "LAST_CALL().MatchArg(index, ...)"}));
        return true;
      }
    }
    if (!slot) return false;
    using Fn = std::function<bool(const D&, std::string*)>;
    const Fn& fn = *static_cast<const Fn*>(slot->Matcher());
    std::get<I + kThisSlot>(matchers_).SetBound({fn, slot->Description(), slot->Foreign()});
    return true;
  }
  template <std::size_t I, class A>
  void CaptureOne(A& arg, Session* s) {
    using T = Param<I>;
    if (s->HasThatSlots() && CaptureThat<I>(arg, s)) return;
    if constexpr (kOutPointer<T>) {
      if (const OutSlotBase* slot = s->FindOutSlot(static_cast<const void*>(arg))) {
        SetOutErased(I, slot->value());
        return;
      }
    } else if constexpr (kOutReference<T>) {
      if (const OutSlotBase* slot = s->FindOutSlot(static_cast<const void*>(&arg))) {
        SetOutErased(I, slot->value());
        return;
      }
    }
    using D = Decay<T>;
    if constexpr (kCopyable<D>) {
      std::get<I + kThisSlot>(matchers_).SetValue(static_cast<const D&>(arg));
    } else if constexpr (!std::is_lvalue_reference_v<T>) {
      std::get<I + kThisSlot>(matchers_).SetValue(std::move(arg));
    }
  }
  template <std::size_t... Is>
  void CaptureForSpy(ArgsRef& a, std::index_sequence<Is...>) {
    captured_.emplace_back(CopyIfPossible<P>(std::get<Is>(a))...);
  }
  template <class T, class A>
  static Storage<Decay<T>> CopyIfPossible(A& a) {
    using D = Decay<T>;
    if constexpr (kStorable<D> && kCopyable<D>) {
      return Storage<D>(std::in_place, a);
    } else {
      return Storage<D>{};
    }
  }

  std::tuple<ArgMatcher<P>...> matchers_;
  bool capture_ = false;
  std::vector<Captured> captured_;
};

}  // namespace internal
}  // namespace MockItNow

#endif  // MOCKITNOW_INTERNAL_EXPECTATION_ARGS_H_
