// How one argument is matched: a recorded value, "any", a predicate or
// another library's matcher, each bound to the argument's type in one place
// (BindMatcher), and the failure text of a mismatch.
// Users must not use this header directly.
#ifndef MOCKITNOW_INTERNAL_ARG_MATCHER_H_
#define MOCKITNOW_INTERNAL_ARG_MATCHER_H_

#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeinfo>

#include "MockItNow/Matchers.h"
#include "MockItNow/internal/core.h"
#include "MockItNow/internal/printer.h"
#include "MockItNow/internal/values.h"

namespace MockItNow {
namespace internal {

// A matcher of another library, taken wherever an argument is matched
// (With(), MatchArg(), MockItNow::That()). MockItNow/gmock.h specialises it
// for Google Mock's matchers, so that nothing of gMock is needed otherwise.
// A specialisation for a matcher type M and an argument type D has value
// true and
//   static std::function<bool(const D&, std::string* explanation)>
//       Bind(const M& m, std::string* description);
template <class M, class D, class = void>
struct ForeignMatcher : std::false_type {};

// A matcher that fixes its own argument type (testing::Matcher<T>), so an
// untyped handle (LAST_CALL()) can take it: `using type = T`.
template <class M, class = void>
struct ForeignTypedMatcher {};

// Deduces the parameter type of a non-generic callable (for erased predicates).
template <class F>
struct CallableArg : CallableArg<decltype(&F::operator())> {};
template <class R, class A>
struct CallableArg<R (*)(A)> {
  using type = Decay<A>;
};
template <class C, class R, class A>
struct CallableArg<R (C::*)(A) const> {
  using type = Decay<A>;
};
template <class C, class R, class A>
struct CallableArg<R (C::*)(A)> {
  using type = Decay<A>;
};

template <class F, class = void>
struct HasCallableArg : std::false_type {};
template <class F>
struct HasCallableArg<F, std::void_t<typename CallableArg<F>::type>> : std::true_type {};
template <class M, class = void>
struct IsForeignTyped : std::false_type {};
template <class M>
struct IsForeignTyped<M, std::void_t<typename ForeignTypedMatcher<M>::type>>
    : std::true_type {};

template <class X>
struct IsPredicateArg : std::false_type {};
template <class F>
struct IsPredicateArg<PredicateArg<F>> : std::true_type {};

// A matcher bound to an argument of type D: what every place that takes one
// (With, MatchArg on either handle, MockItNow::That) turns it into, so the
// kinds of matcher are told apart here only. `foreign`: another library's
// matcher, which describes itself ("is > 3") and may explain a mismatch.
template <class D>
struct BoundMatcher {
  std::function<bool(const D&, std::string*)> fn;
  std::string description;
  bool foreign = false;
};

// Whether BindMatcher<D> takes an M: MockItNow::Any, MockItNow::Matches(fn),
// a foreign matcher for D (MockItNow/gmock.h), or a predicate on a const D&.
template <class M, class D>
struct PredicateTakes : std::false_type {};
template <class F, class D>
struct PredicateTakes<PredicateArg<F>, D> : std::is_invocable_r<bool, const F&, const D&> {};
template <class M, class D>
constexpr bool kBindable = std::is_same_v<M, AnyArg> || PredicateTakes<M, D>::value ||
                           ForeignMatcher<M, D>::value ||
                           std::is_invocable_r_v<bool, const M&, const D&>;

template <class D, class M>
BoundMatcher<D> BindMatcher(const M& m, std::string predicate_description = "<predicate>") {
  static_assert(kBindable<M, D>, "MockItNow: BindMatcher: callers check kBindable first");
  BoundMatcher<D> b;
  if constexpr (std::is_same_v<M, AnyArg>) {
    b.fn = [](const D&, std::string*) { return true; };
    b.description = "_";
  } else if constexpr (PredicateTakes<M, D>::value) {
    auto fn = m.fn;
    b.fn = [fn](const D& v, std::string*) { return static_cast<bool>(fn(v)); };
    b.description = m.description;
  } else if constexpr (ForeignMatcher<M, D>::value) {
    b.fn = ForeignMatcher<M, D>::Bind(m, &b.description);
    b.foreign = true;
  } else if constexpr (kBindable<M, D>) {
    b.fn = [m](const D& v, std::string*) { return static_cast<bool>(m(v)); };
    b.description = std::move(predicate_description);
  }
  return b;
}

template <class A, class F>
ErasedPredicate EraseBound(const F& fn, std::string description) {
  BoundMatcher<A> b = BindMatcher<A>(fn, std::move(description));
  ErasedPredicate p;
  p.type = &typeid(A);
  p.fn = [f = std::move(b.fn)](const void* v, std::string* why) {
    return f(*static_cast<const A*>(v), why);
  };
  p.description = std::move(b.description);
  p.foreign = b.foreign;
  return p;
}

// An untyped handle's MatchArg: the matcher itself must fix the argument's
// type (a predicate's parameter, a testing::Matcher<T>).
template <class F>
ErasedPredicate ErasePredicate(F fn, std::string description) {
  if constexpr (IsForeignTyped<F>::value) {
    return EraseBound<Decay<typename ForeignTypedMatcher<F>::type>>(fn, std::move(description));
  } else {
    static_assert(HasCallableArg<std::decay_t<F>>::value,
                  "MockItNow: MatchArg(index, m) on LAST_CALL() or EXPECT_RETURN takes a "
                  "predicate with one parameter of the argument's type, or a "
                  "testing::Matcher<T>; a polymorphic Google Mock matcher "
                  "(testing::Gt(3), testing::Pointee(7)) needs the argument's type: "
                  "write testing::Matcher<int*>(testing::Pointee(7)), use "
                  "MOCKITNOW_EXPECT_CALL(fn).With(...), or pass MockItNow::That(matcher) "
                  "as the argument of the recorded call");
    if constexpr (HasCallableArg<std::decay_t<F>>::value)
      return EraseBound<typename CallableArg<std::decay_t<F>>::type>(fn, std::move(description));
    else
      return ErasedPredicate{};
  }
}

// How one argument is matched.
template <class T>
class ArgMatcher {
 public:
  using D = Decay<T>;
  enum class Kind { kAny, kValue, kPred, kUnknown };

  void SetAny() { kind_ = Kind::kAny; }
  // Recorded by a backend that cannot read the value: matches nothing.
  void SetUnknown() { kind_ = Kind::kUnknown; }
  bool IsAny() const { return kind_ == Kind::kAny; }
  // The backend could not read the actual value: only "any" matches.
  bool MatchesUnread(std::size_t index, const Registration* reg, std::string* why) const {
    if (kind_ == Kind::kAny) return true;
    if (why)
      *why = Cat({Name(index),
                  kind_ == Kind::kUnknown ? " was not read when it was recorded: matching it "
                                          : ": matching it ",
                  NoArgsReason(reg)});
    return false;
  }
  // Takes the value from a recorded or direct call; types that can be neither
  // copied nor moved stay "any".
  template <class V>
  void SetValue(V&& v) {
    if constexpr (kStorable<D>) {
      if constexpr (std::is_constructible_v<D, V&&>) {
        value_.reset();
        value_.emplace(std::forward<V>(v));
        kind_ = Kind::kValue;
      } else if constexpr (std::is_copy_constructible_v<D>) {
        value_.reset();
        value_.emplace(static_cast<const D&>(v));
        kind_ = Kind::kValue;
      }
      if constexpr (kText) KeepText();
    }
  }
  // A predicate, or another library's matcher (BindMatcher made either).
  void SetBound(BoundMatcher<D> b) {
    pred_ = std::move(b.fn);
    desc_ = std::move(b.description);
    foreign_ = b.foreign;
    kind_ = Kind::kPred;
  }
  // Long texts print elided: say where they differ.
  static std::string TextDifference(const D& a, const D& b) {
    if constexpr (std::is_same_v<D, std::string> || std::is_same_v<D, std::string_view>) {
      if (a.size() > 512 || b.size() > 512)
        return Cat({"; ", FirstDifference(a.data(), a.size(), b.data(), b.size())});
    } else if constexpr (kText) {
      if (a && b) {
        const std::size_t na = std::strlen(a), nb = std::strlen(b);
        if (na > 512 || nb > 512) return Cat({"; ", FirstDifference(a, na, b, nb)});
      }
    }
    (void)a;
    (void)b;
    return "";
  }
  static std::string Name(std::size_t index) { return ArgumentName(index); }
  bool Matches(const D& actual, std::size_t index, const Registration* reg,
               std::string* why) const {
    switch (kind_) {
      case Kind::kAny:
        return true;
      case Kind::kUnknown:
        if (why)
          *why = Cat({Name(index), " was not read when it was recorded: matching it ",
                      NoArgsReason(reg)});
        return false;
      case Kind::kPred: {
        std::string explanation;
        if (pred_(actual, &explanation)) return true;
        if (why) {
          if (foreign_)
            *why = Cat({Name(index), " is ", PrintValue(actual),
                        explanation.empty() ? "" : " (", explanation,
                        explanation.empty() ? "" : ")", ", expected a value that ", desc_});
          else
            *why = Cat({Name(index), " is ", PrintValue(actual), ", which does not satisfy ",
                        desc_});
        }
        return false;
      }
      case Kind::kValue:
        if constexpr (kStorable<D>) {
          bool comparable = true;
          if (ValuesEqual<D>(*value_, actual, &comparable)) return true;
          if (why) {
            if (!comparable) {
              const std::string i = std::to_string(index);
              *why = Cat({"argument ", i, " has type ", Prettify(Demangle(typeid(D).name())),
                          ", which has no operator==: use IgnoreArg(", i, ") or MatchArg(", i,
                          ", predicate)"});
            } else {
              *why = Cat({Name(index), " is ", PrintValue(actual), ", expected ",
                          PrintValue(*value_), TextDifference(actual, *value_)});
            }
          }
          return false;
        }
        return true;
    }
    return false;
  }
  // For ExpectationBase::ConstantCallOf: this argument, passed in an
  // integer register, is matched by comparing the register's low bits (its
  // width: the caller leaves the rest undefined) with `*value`; false if it
  // is matched otherwise (a predicate, a C string's content, not read).
  bool RegisterCompare(std::uint64_t* value, std::uint64_t* mask) const {
    constexpr bool kScalar =
        (std::is_integral_v<D> || std::is_enum_v<D> || std::is_pointer_v<D>) && !kText &&
        sizeof(D) <= sizeof(std::uint64_t);
    if constexpr (kScalar) {
      constexpr std::uint64_t kWidth =
          sizeof(D) == 8 ? ~std::uint64_t{0} : (std::uint64_t{1} << (8 * sizeof(D))) - 1;
      if (kind_ == Kind::kAny) {
        *value = 0;
        *mask = 0;
        return true;
      }
      if (kind_ != Kind::kValue || !value_) return false;
      std::uint64_t bits = 0;
      if constexpr (std::is_pointer_v<D>) {
        bits = reinterpret_cast<std::uintptr_t>(*value_);
      } else if constexpr (std::is_enum_v<D>) {
        bits = static_cast<std::uint64_t>(static_cast<std::underlying_type_t<D>>(*value_));
      } else {
        bits = static_cast<std::uint64_t>(*value_);
      }
      *value = bits & kWidth;
      *mask = kWidth;
      return true;
    } else {
      (void)value;
      (void)mask;
      return false;
    }
  }
  std::string Describe() const {
    switch (kind_) {
      case Kind::kAny:
        return "_";
      case Kind::kUnknown:
        return "<not read>";
      case Kind::kPred:
        return desc_;
      case Kind::kValue:
        if constexpr (kStorable<D>) return PrintValue(*value_);
        return "_";
    }
    return "_";
  }

 private:
  // C strings are compared by content and string views refer to the
  // caller's characters: both are copied when they are taken, so a
  // recorded argument whose buffer is gone (path.c_str() of a temporary)
  // still matches, and prints, what was recorded.
  static constexpr bool kText =
      std::is_same_v<D, const char*> || std::is_same_v<D, char*> ||
      std::is_same_v<D, std::string_view>;
  void KeepText() {
    if constexpr (std::is_same_v<D, std::string_view>) {
      text_ = std::make_shared<std::string>(*value_);
      *value_ = std::string_view(*text_);
    } else if constexpr (kText) {
      if (!*value_) return;
      text_ = std::make_shared<std::string>(*value_);
      *value_ = const_cast<D>(text_->c_str());
    }
  }
  Kind kind_ = Kind::kAny;
  Storage<D> value_;
  std::shared_ptr<std::string> text_;  // kText: what value_ points into
  std::function<bool(const D&, std::string*)> pred_;
  std::string desc_;
  bool foreign_ = false;
};

}  // namespace internal
}  // namespace MockItNow

#endif  // MOCKITNOW_INTERNAL_ARG_MATCHER_H_
