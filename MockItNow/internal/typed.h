// The typed half of MockItNow: one trampoline per mocked signature.
//
// The thunk jumps to Trampoline<...>::Call with the caller's registers and
// stack untouched, and Call has exactly the mocked function's signature, so
// the compiler does all ABI work (sret, x87 returns, callee-pop, invisible
// references, exceptions). Inside, everything is ordinary typed C++: argument
// capture, matching, out-parameters, return values, throws, call-through.
// Users must not use this header directly.
#ifndef MOCKITNOW_INTERNAL_TYPED_H_
#define MOCKITNOW_INTERNAL_TYPED_H_

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <cstring>
#include <exception>
#include <functional>
#include <memory>
#include <string_view>
#include <optional>
#include <string>
#include <tuple>
#include <type_traits>
#include <typeinfo>
#include <utility>
#include <variant>
#include <vector>

#include "MockItNow/internal/callconv.h"
#include "MockItNow/internal/core.h"
#include "MockItNow/internal/printer.h"

namespace MockItNow {

// Matches any value of an argument (direct API: .With(MockItNow::Any, 3)).
struct AnyArg {};
inline constexpr AnyArg Any{};

// Matches an argument with a predicate (direct API).
//
//   MOCKITNOW_EXPECT_CALL(Parse).With(MockItNow::Matches(
//       [](const std::string& s) { return !s.empty(); }, "non-empty"));
template <class F>
struct PredicateArg {
  F fn;
  std::string description;
};
template <class F>
PredicateArg<F> Matches(F fn, std::string description = "<predicate>") {
  return {std::move(fn), std::move(description)};
}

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

template <class T>
using Decay = std::remove_cv_t<std::remove_reference_t<T>>;

// Opaque handles (`struct Db;`, defined only inside a C library) are used
// through pointers and references alone, so every trait that needs the
// complete type is asked behind IsComplete (printer.h), lazily:
// std::conjunction instantiates no further than the first false. A signature
// is only mocked the same way everywhere if its pointees are complete in
// every test TU that mocks it or in none of them.

template <class D>
constexpr bool kStorable =
    std::conjunction_v<std::is_object<D>, IsComplete<D>,
                       std::negation<std::is_abstract<D>>,
                       std::negation<std::is_array<D>>,
                       std::disjunction<std::is_copy_constructible<D>,
                                        std::is_move_constructible<D>>>;
template <class D>
constexpr bool kCopyable =
    std::conjunction_v<IsComplete<D>, std::is_copy_constructible<D>>;

template <class D>
using Storage = std::conditional_t<kStorable<D>, std::optional<D>, std::monostate>;

template <class T, class = void>
struct HasEqual : std::false_type {};
template <class T>
struct HasEqual<T, std::void_t<decltype(static_cast<bool>(
                       std::declval<const T&>() == std::declval<const T&>()))>>
    : std::true_type {};

template <class T>
struct IsComplex : std::false_type {};
template <class F>
struct IsComplex<std::complex<F>> : std::true_type {};

// GCC/Clang vector types (__m128, __m256d, ...): subscriptable scalars that
// are not pointers; their == yields a lane mask, not a bool.
template <class T, class = void>
struct IsSimdVector : std::false_type {};
template <class T>
struct IsSimdVector<T, std::void_t<decltype(std::declval<const T&>()[0])>>
    : std::bool_constant<!std::is_class_v<T> && !std::is_pointer_v<T> &&
                         !std::is_array_v<T> && std::is_trivially_copyable_v<T>> {};

// The bytes of a floating-point object that hold its value (x87 long
// double: 10 of its 12 or 16; the rest is padding with arbitrary contents).
template <class D>
constexpr std::size_t ValueBytes() {
  if constexpr (std::numeric_limits<D>::digits == 64 && sizeof(D) > 10) return 10;
  return sizeof(D);
}

template <class D>
bool ValuesEqual(const D& a, const D& b, bool* comparable) {
  if constexpr (std::is_pointer_v<D> &&
                std::is_same_v<std::remove_cv_t<std::remove_pointer_t<D>>, char>) {
    if (!a || !b) return a == b;
    return std::strcmp(a, b) == 0;
  } else if constexpr (std::is_floating_point_v<D>) {
    if (a == b) return true;
    // NaNs match the same NaN (sign and payload included), and nothing else.
    // The quiet bit is not compared: an x87 load or store (i386 copies
    // floats through st(0)) quiets a signalling NaN, so the recorded copy of
    // an sNaN argument may differ from the caller's in that bit alone.
    if (!std::isnan(a) || !std::isnan(b)) return false;
    unsigned char x[sizeof(D)] = {}, y[sizeof(D)] = {};
    std::memcpy(x, &a, ValueBytes<D>());
    std::memcpy(y, &b, ValueBytes<D>());
    constexpr int kQuiet = std::numeric_limits<D>::digits - 2;  // bit index
    x[kQuiet / 8] |= static_cast<unsigned char>(1u << (kQuiet % 8));
    y[kQuiet / 8] |= static_cast<unsigned char>(1u << (kQuiet % 8));
    return std::memcmp(x, y, ValueBytes<D>()) == 0;
  } else if constexpr (IsComplex<D>::value) {
    // Component-wise with the rule above (operator== never matches a NaN).
    const auto ar = a.real(), br = b.real(), ai = a.imag(), bi = b.imag();
    return ValuesEqual(ar, br, comparable) && ValuesEqual(ai, bi, comparable);
  } else if constexpr (IsSimdVector<D>::value) {
    // SIMD registers match bit for bit.
    return std::memcmp(&a, &b, sizeof(D)) == 0;
  } else if constexpr (HasEqual<D>::value) {
    return static_cast<bool>(a == b);
  } else {
    (void)a;
    (void)b;
    *comparable = false;
    return false;
  }
}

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
      *why = Name(index) +
             (kind_ == Kind::kUnknown ? " was not read when it was recorded: matching it "
                                      : ": matching it ") +
             NoArgsReason(reg);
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
        return "; " + FirstDifference(a.data(), a.size(), b.data(), b.size());
    } else if constexpr (kText) {
      if (a && b) {
        const std::size_t na = std::strlen(a), nb = std::strlen(b);
        if (na > 512 || nb > 512) return "; " + FirstDifference(a, na, b, nb);
      }
    }
    (void)a;
    (void)b;
    return "";
  }
  static std::string Name(std::size_t index) {
    return index == ~std::size_t{0} ? std::string("the object (this)")
                                    : "argument " + std::to_string(index);
  }
  bool Matches(const D& actual, std::size_t index, const Registration* reg,
               std::string* why) const {
    switch (kind_) {
      case Kind::kAny:
        return true;
      case Kind::kUnknown:
        if (why) *why = Name(index) + " was not read when it was recorded: matching it " +
                        NoArgsReason(reg);
        return false;
      case Kind::kPred: {
        std::string explanation;
        if (pred_(actual, &explanation)) return true;
        if (why) {
          if (foreign_)
            *why = Name(index) + " is " + PrintValue(actual) +
                   (explanation.empty() ? "" : " (" + explanation + ")") +
                   ", expected a value that " + desc_;
          else
            *why = Name(index) + " is " + PrintValue(actual) +
                   ", which does not satisfy " + desc_;
        }
        return false;
      }
      case Kind::kValue:
        if constexpr (kStorable<D>) {
          bool comparable = true;
          if (ValuesEqual<D>(*value_, actual, &comparable)) return true;
          if (why) {
            if (!comparable)
              *why = "argument " + std::to_string(index) + " has type " +
                     Prettify(Demangle(typeid(D).name())) +
                     ", which has no operator==: use IgnoreArg(" +
                     std::to_string(index) + ") or MatchArg(" +
                     std::to_string(index) + ", predicate)";
            else
              *why = Name(index) + " is " + PrintValue(actual) + ", expected " +
                     PrintValue(*value_) + TextDifference(actual, *value_);
          }
          return false;
        }
        return true;
    }
    return false;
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

// Whether a value of type V can be what a function returning R returns:
// R built from V, or (R a reference) bound to V's object. The pointee of an
// opaque pointer or reference is only asked about when it is complete.
template <class R, class V>
constexpr bool Returnable() {
  using T = std::remove_cv_t<std::remove_reference_t<R>>;
  using U = std::remove_reference_t<V>;
  if constexpr (std::is_reference_v<R> && std::is_lvalue_reference_v<V> &&
                std::is_convertible_v<U*, std::remove_reference_t<R>*>) {
    return true;
  } else if constexpr (IsComplete<T>::value) {
    return std::is_constructible_v<T, V&&>;
  } else {
    return std::is_convertible_v<V&&, T>;
  }
}
template <class R, class V>
constexpr void CheckReturnable() {
  static_assert(Returnable<R, V>(),
                "MockItNow: the value given to EXPECT_RETURN, Return or DefaultReturn "
                "cannot be converted to the function's return type (R in this "
                "error's context; V is the value's type): give a value of that type");
}

template <class R>
struct ReturnHolder {
  using Stored = std::remove_cv_t<R>;
  template <class V>
  void Set(V&& v) {
    value.reset();
    value.emplace(std::forward<V>(v));
    taken = false;
  }
  bool Has() const { return value.has_value(); }
  std::optional<Stored> value;
  bool taken = false;
};

template <class T>
struct ReturnHolder<T&> {
  template <class V>
  void Set(V&& v) {
    using U = std::remove_reference_t<V>;
    if constexpr (std::is_lvalue_reference_v<V> &&
                  std::is_convertible_v<U*, T*>) {
      ptr = &v;  // an lvalue: return a reference to the caller's object
    } else if constexpr (std::is_constructible_v<std::remove_cv_t<T>, V&&>) {
      owned = std::make_shared<std::remove_cv_t<T>>(std::forward<V>(v));
      ptr = owned.get();  // a temporary: keep a copy for the Mocker's life
    } else {
      static_assert(std::is_lvalue_reference_v<V>,
                    "MockItNow: the value cannot be bound to the returned reference");
    }
  }
  bool Has() const { return ptr != nullptr; }
  T* ptr = nullptr;
  std::shared_ptr<std::remove_cv_t<T>> owned;
};

template <>
struct ReturnHolder<void> {
  bool Has() const { return false; }
};

template <std::size_t N, class F, std::size_t... Is>
void ForIndexImpl(std::size_t i, F& f, std::index_sequence<Is...>) {
  ((i == Is ? (f(std::integral_constant<std::size_t, Is>{}), 0) : 0), ...);
}
template <std::size_t N, class F>
void ForIndex(std::size_t i, F&& f) {
  ForIndexImpl<N>(i, f, std::make_index_sequence<N>{});
}

template <class T>
constexpr bool kOutPointer =
    std::is_pointer_v<Decay<T>> &&
    !std::is_const_v<std::remove_pointer_t<Decay<T>>> &&
    !std::is_void_v<std::remove_pointer_t<Decay<T>>> &&
    !std::is_function_v<std::remove_pointer_t<Decay<T>>>;
template <class T>
constexpr bool kOutReference =
    std::is_lvalue_reference_v<T> && !std::is_const_v<std::remove_reference_t<T>>;

template <class T>
using OutPointee = std::conditional_t<kOutPointer<T>,
                                      std::remove_pointer_t<Decay<T>>,
                                      std::remove_reference_t<T>>;

// Whether converting the arithmetic value v to T is defined at all: floating
// into floating within T's range (or infinite); floating into integer when
// the truncated value is in T's range (NaN never). The bounds are exact in V
// (T's lowest is 0 or -2^digits, and 2^digits), so no conversion of an
// out-of-range value happens here. Integer sources always convert.
template <class T, class V>
bool ConversionDefined(const V& v) {
  if constexpr (std::is_floating_point_v<V> && std::is_floating_point_v<T>) {
    return !(std::fabs(v) > static_cast<V>(std::numeric_limits<T>::max())) || std::isinf(v);
  } else if constexpr (std::is_floating_point_v<V> && std::is_arithmetic_v<T> &&
                       !std::is_same_v<T, bool>) {
    return std::trunc(v) >= static_cast<V>(std::numeric_limits<T>::lowest()) &&
           v < std::ldexp(V(1), std::numeric_limits<T>::digits);
  } else {
    (void)v;
    return true;
  }
}

// Whether the arithmetic value v keeps its value as a T, so that a value given
// to EXPECT_RETURN, Return or SetOut is never silently changed (5000000000LL
// into an int, 2.9 into an int, -1 into an unsigned). Rounding between
// floating types is not a loss (0.1 into a float); overflowing to infinity is.
// Non-arithmetic types are not judged here (their constructors decide).
template <class T, class V>
bool KeepsValue(const V& v) {
  if constexpr (!std::is_arithmetic_v<T> || !std::is_arithmetic_v<V> ||
                std::is_same_v<T, V> || std::is_same_v<V, bool>) {
    (void)v;
    return true;
  } else if constexpr (std::is_same_v<T, bool>) {
    return v == V(0) || v == V(1);
  } else if constexpr (std::is_floating_point_v<T> && std::is_floating_point_v<V>) {
    return ConversionDefined<T>(v) || sizeof(T) >= sizeof(V);  // rounding is no loss
  } else if constexpr (std::is_floating_point_v<V>) {  // floating into integer
    return std::trunc(v) == v && ConversionDefined<T>(v);
  } else if constexpr (std::is_floating_point_v<T>) {  // integer into floating
    const T t = static_cast<T>(v);
    return t >= static_cast<T>(std::numeric_limits<V>::lowest()) &&
           t < std::ldexp(T(1), std::numeric_limits<V>::digits) && static_cast<V>(t) == v;
  } else {  // integer into integer
    const T t = static_cast<T>(v);
    return static_cast<V>(t) == v && (v < V(0)) == (t < T(0));
  }
}

// The sentence a lossy value gets: "the value 2.9 (double) would become 2 as
// int"; `target` says what has that type.
template <class T, class V>
std::string LossText(const V& v, const std::string& target) {
  if constexpr (!std::is_arithmetic_v<T> || !std::is_arithmetic_v<V>) {
    (void)v;
    (void)target;
    return std::string();  // not judged: KeepsValue is true for such pairs
  } else {
    const bool defined = ConversionDefined<T>(v);  // else there is no value to show
    return "the value " + PrintValue(v) + " (" + TypeName<V>() + ") " +
           (defined ? "would become " + PrintValue(static_cast<T>(v)) + " as "
                    : std::string("does not fit in ")) +
           TypeName<T>() + ", " + target +
           ": give a value of that type (a cast says the change is meant)";
  }
}

// Tries to read an arithmetic value of any common type out of `a` as T. A
// value that T cannot hold unchanged is refused with `*loss` set (the caller
// reports it, naming what receives it as `target`).
template <class T>
bool AnyToArithmetic(const std::any& a, T* out, std::string* loss = nullptr,
                     const std::string& target = std::string()) {
  if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
#define MOCKITNOW_TRY_(U)                                            \
  if (auto* p = std::any_cast<U>(&a)) {                              \
    if constexpr (std::is_arithmetic_v<T>) {                         \
      if (loss && !KeepsValue<T>(*p)) {                              \
        *loss = LossText<T>(*p, target);                             \
        return false;                                                \
      }                                                              \
    }                                                                \
    *out = static_cast<T>(*p);                                       \
    return true;                                                     \
  }
    MOCKITNOW_TRY_(int)
    MOCKITNOW_TRY_(unsigned)
    MOCKITNOW_TRY_(long)
    MOCKITNOW_TRY_(unsigned long)
    MOCKITNOW_TRY_(long long)
    MOCKITNOW_TRY_(unsigned long long)
    MOCKITNOW_TRY_(double)
    MOCKITNOW_TRY_(float)
    MOCKITNOW_TRY_(bool)
    MOCKITNOW_TRY_(char)
#undef MOCKITNOW_TRY_
  }
  (void)a;
  (void)out;
  return false;
}

// An expectation for one signature. M: the first parameter is `this`.
// C: the calling convention (call-through calls the body with it).
template <CallConv C, bool M, class R, class... P>
class TypedExpectation : public ExpectationBase {
 public:
  using ArgsRef = std::tuple<std::remove_reference_t<P>&...>;
  static constexpr std::size_t kSelf = M ? 1 : 0;
  static constexpr std::size_t kCount = sizeof...(P);
  static constexpr std::size_t kArity = kCount - kSelf;
  static constexpr std::size_t kThisIndex = ~std::size_t{0};  // names `this`
  template <std::size_t I>
  using Param = std::tuple_element_t<I + kSelf, std::tuple<P...>>;

  explicit TypedExpectation(Registration* reg) : ExpectationBase(reg) {}

  // ----- direct API (also reachable from a typed CallHandle) -----

  // Sets one matcher per argument: a value, MockItNow::Any, or Matches(fn).
  template <class... Ms>
  TypedExpectation& With(Ms&&... ms) {
    static_assert(sizeof...(Ms) == kArity,
                  "MockItNow: With() needs exactly one matcher per argument");
    WithImpl(std::index_sequence_for<Ms...>{}, std::forward<Ms>(ms)...);
    return *this;
  }
  template <class V>
  TypedExpectation& Return(V&& v) {
    static_assert(!std::is_void_v<R>, "MockItNow: Return() on a void function");
    if constexpr (!std::is_void_v<R>) {
      CheckReturnable<R, V>();
      if (!KeepsValue<Decay<R>>(v)) {
        Usage("Return(): " + LossText<Decay<R>>(v, "the return type of " + reg_->name));
        return *this;
      }
      if constexpr (Returnable<R, V>()) ret_.Set(std::forward<V>(v));
      action_ = ActionKind::kReturn;
    }
    return *this;
  }
  template <class E>
  TypedExpectation& Throw(E e) {
    SetThrow(std::make_exception_ptr(std::move(e)));
    return *this;
  }
  template <class F>
  TypedExpectation& Invoke(F fn) {
    if constexpr (std::is_invocable_v<F&, std::remove_reference_t<P>&...>) {
      invoke_ = [fn](ArgsRef& a) mutable -> R {
        return std::apply([&](auto&... x) -> R { return fn(x...); }, a);
      };
    } else {
      static_assert(M, "MockItNow: Invoke() callable does not accept the arguments");
      invoke_ = [fn](ArgsRef& a) mutable -> R {
        return std::apply(
            [&](auto&, auto&... x) -> R { return fn(x...); }, a);
      };
    }
    action_ = ActionKind::kInvoke;
    return *this;
  }
  // Matches argument `index` (0-based, `this` not counted) with a predicate
  // on its type or another library's matcher; the type is known here, so a
  // polymorphic Google Mock matcher (MockItNow/gmock.h) is taken as it is:
  //   MOCKITNOW_EXPECT_CALL(Store::Put).MatchArg(1, testing::Pointee(7));
  template <class Mm>
  TypedExpectation& MatchArg(std::size_t index, Mm m,
                             std::string description = "<predicate>") {
    if (!CheckIndex(index, "MatchArg")) return *this;
    ForIndex<kArity>(index, [&](auto I) {
      using D = Decay<Param<I>>;
      auto& matcher = std::get<I + kSelf>(matchers_);
      (void)matcher;
      if constexpr (kBindable<Mm, D>) {
        matcher.SetBound(BindMatcher<D>(m, description));
      } else {
        Usage("MatchArg(" + std::to_string(index) + "): argument " +
              std::to_string(index) + " of " + reg_->name + " is " + TypeName<D>() +
              ", which the matcher or predicate given (" +
              Prettify(Demangle(typeid(Mm).name())) + ") cannot take");
      }
    });
    return *this;
  }
  TypedExpectation& CallOriginal() {
    SetCallOriginal();
    return *this;
  }
  // Writes `v` through out-parameter I (a pointer or non-const reference).
  template <std::size_t I, class V>
  TypedExpectation& SetArg(V v) {
    if constexpr (kOutPointer<Param<I>> || kOutReference<Param<I>>) {
      using U = std::remove_cv_t<OutPointee<Param<I>>>;
      if (!KeepsValue<U>(v)) {
        Usage("SetArg<" + std::to_string(I) + ">: " +
              LossText<U>(v, "what argument " + std::to_string(I) + " of " + reg_->name +
                                 " receives"));
        return *this;
      }
    }
    AddOut<I>(std::move(v));
    return *this;
  }
  TypedExpectation& Times(unsigned n) {
    min = max = n;
    return *this;
  }
  // AtLeast(n): no upper bound; AtMost(n): zero calls are fine. Combined,
  // AtLeast(a).AtMost(b) means a..b in either order.
  TypedExpectation& AtLeast(unsigned n) {
    min = n;
    if (!at_most_) max = ~0u;
    at_least_ = true;
    return *this;
  }
  TypedExpectation& AtMost(unsigned n) {
    max = n;
    if (!at_least_ || min > n) min = at_least_ ? n : 0;
    at_most_ = true;
    return *this;
  }
  TypedExpectation& AnyNumber() {
    min = 0;
    max = ~0u;
    return *this;
  }
  // Only calls on this object match (members).
  TypedExpectation& OnObject(const void* object) {
    static_assert(M, "MockItNow: OnObject() is for member functions");
    if constexpr (M) {
      using Self = std::tuple_element_t<0, std::tuple<P...>>;
      std::get<0>(matchers_).SetValue(static_cast<Self>(const_cast<void*>(object)));
    }
    return *this;
  }

  // ----- spy results -----
  using Captured = std::tuple<Storage<Decay<P>>...>;
  void EnableCapture() { capture_ = true; }
  const std::vector<Captured>& captured() const { return captured_; }

  // ----- ExpectationBase -----
  bool Matches(const void* args, std::string* why) const override {
    if (!args) return MatchesWithoutArgs(why, std::make_index_sequence<kCount>{});
    const ArgsRef& a = *static_cast<const ArgsRef*>(args);
    return MatchImpl(a, why, std::make_index_sequence<kCount>{});
  }
  std::string DescribeExpected() const override {
    std::string s = "(";
    DescribeImpl(s, std::make_index_sequence<kCount>{});
    s += ")";
    if constexpr (M) {
      if (std::get<0>(matchers_).Describe() != "_")
        s += " on object " + std::get<0>(matchers_).Describe();
    }
    return s;
  }
  void IgnoreArg(std::size_t index) override {
    if (!CheckIndex(index, "IgnoreArg")) return;
    ForIndex<kArity>(index, [&](auto I) { std::get<I + kSelf>(matchers_).SetAny(); });
  }
  void IgnoreArgs() override {
    std::apply([](auto&... m) { (m.SetAny(), ...); }, matchers_);
  }
  void MatchArgErased(std::size_t index, ErasedPredicate pred) override {
    if (!CheckIndex(index, "MatchArg")) return;
    ForIndex<kArity>(index, [&](auto I) {
      using D = Decay<Param<I>>;
      if constexpr (!IsComplete<D>::value) {
        Usage("MatchArg(" + std::to_string(index) + "): argument " +
              std::to_string(index) + " of " + reg_->name + " refers to " +
              TypeName<D>() + ", an incomplete type: match it with "
              "MOCKITNOW_EXPECT_CALL(...).With(MockItNow::Matches(predicate))");
        return;
      } else if (*pred.type != typeid(D)) {
        Usage("MatchArg(" + std::to_string(index) + "): the predicate takes " +
              Prettify(Demangle(pred.type->name())) + " but argument " +
              std::to_string(index) + " of " + reg_->name + " is " +
              Prettify(Demangle(typeid(D).name())));
        return;
      }
      auto fn = pred.fn;
      std::get<I + kSelf>(matchers_).SetBound(
          {[fn](const D& v, std::string* why) { return fn(&v, why); }, pred.description,
           pred.foreign});
    });
  }
  void SetOutErased(std::size_t index, const std::any& value) override {
    if (!CheckIndex(index, "SetOut")) return;
    ForIndex<kArity>(index, [&](auto I) {
      using T = Param<I>;
      if constexpr ((kOutPointer<T> || kOutReference<T>) &&
                    !IsComplete<OutPointee<T>>::value) {
        Usage("SetOut(" + std::to_string(index) + "): argument " + std::to_string(index) +
              " of " + reg_->name + " points to " + TypeName<OutPointee<T>>() +
              ", an incomplete type: no value of it can be written (a pointer to "
              "pointer, " + TypeName<OutPointee<T>>() + "**, can receive a pointer)");
      } else if constexpr (kOutPointer<T> || kOutReference<T>) {
        using V = std::remove_cv_t<OutPointee<T>>;
        if constexpr (std::is_copy_constructible_v<V> && std::is_copy_assignable_v<V>) {
          if (auto* p = std::any_cast<V>(&value)) {
            AddOut<I>(*p);
            return;
          }
          if constexpr (std::is_constructible_v<V, const char*>) {
            if (auto* p = std::any_cast<const char*>(&value)) {
              AddOut<I>(V(*p));
              return;
            }
          }
          V converted{};
          if constexpr (std::is_default_constructible_v<V>) {
            std::string loss;
            if (AnyToArithmetic<V>(value, &converted, &loss,
                                   "what argument " + std::to_string(index) + " of " +
                                       reg_->name + " receives")) {
              AddOut<I>(converted);
              return;
            }
            if (!loss.empty()) {
              Usage("SetOut(" + std::to_string(index) + "): " + loss);
              return;
            }
          }
        }
        Usage("SetOut(" + std::to_string(index) + "): the value has type " +
              Prettify(Demangle(value.type().name())) + " but argument " +
              std::to_string(index) + " of " + reg_->name + " receives " +
              Prettify(Demangle(typeid(V).name())));
      } else {
        Usage("SetOut(" + std::to_string(index) + "): argument " +
              std::to_string(index) + " of " + reg_->name + " has type " +
              TypeName<T>() +
              ", not a pointer or reference to non-const: nothing can be written "
              "through it");
      }
    });
  }
  void SetReturnErased(const std::any& value) override {
    if constexpr (std::is_void_v<R>) {
      Usage("Return(): " + reg_->name + " returns void");
    } else {
      using S = Decay<R>;
      if constexpr (kCopyable<S>) {
        if (auto* p = std::any_cast<S>(&value)) {
          SetReturnCopy(*p);
          return;
        }
        if constexpr (std::is_constructible_v<S, const char*>) {
          if (auto* p = std::any_cast<const char*>(&value)) {
            SetReturnCopy(S(*p));
            return;
          }
        }
        if constexpr (std::is_default_constructible_v<S>) {
          S converted{};
          std::string loss;
          if (AnyToArithmetic<S>(value, &converted, &loss,
                                 "the return type of " + reg_->name)) {
            SetReturnCopy(converted);
            return;
          }
          if (!loss.empty()) {
            Usage("Return(): " + loss);
            return;
          }
        }
      }
      Usage("Return(): the value has type " + Prettify(Demangle(value.type().name())) +
            " but " + reg_->name + " returns " +
            DeclaredTypeName<R>());
    }
  }
  const std::type_info& ReturnType() const override { return typeid(TypeTag<R>); }
  void* ReturnHolder() override {
    action_ = ActionKind::kReturn;
    return &ret_;
  }

  // ----- used by the trampoline -----

  // RECORD: every argument becomes the expected value; MockItNow::Out slots
  // become out-parameters.
  void CaptureRecorded(ArgsRef& args, Session* s) {
    CaptureImpl(args, s, std::make_index_sequence<kArity>{});
    bool that = false;
    if (s->DropUntakenOutSlots(&that)) {
      if (that)
        Usage("MockItNow::That() was given to a call before " + reg_->name +
              " that was not recorded (a function that is not registered), or to a "
              "parameter it cannot stand for (an rvalue reference): That(matcher) "
              "stands for an argument of a recorded call");
      else
        Usage("MockItNow::Out() was given to a parameter of " + reg_->name +
              " taken by value (or to a call before it that was not recorded); Out() "
              "stands for an out-parameter, a pointer or non-const reference the "
              "call writes through: pass the value itself to expect it");
    }
  }

  static std::string PrintArgs(const void* args) {
    if (!args) return kArity == 0 ? "()" : "(arguments not read by this backend)";
    const ArgsRef& a = *static_cast<const ArgsRef*>(args);
    std::string s = "(";
    PrintImpl(a, s, std::make_index_sequence<kArity>{});
    return s + ")";
  }

  R Perform(ArgsRef& args) {
    for (auto& out : outs_) out(args);
    if (capture_) CaptureForSpy(args, std::make_index_sequence<kCount>{});
    switch (action_) {
      case ActionKind::kThrow:
        std::rethrow_exception(throw_);
      case ActionKind::kInvoke:
        return invoke_(args);
      case ActionKind::kCallOriginal:
        return CallThrough(reg_, args);
      case ActionKind::kReturn:
        if constexpr (!std::is_void_v<R>) return TakeReturn();
        return Nothing(reg_, &args);
      case ActionKind::kNone:
        break;
    }
    // An expectation that says nothing to return: with the arguments at
    // hand, Nothing() can run the real function where no value can be made.
    return Nothing(reg_, &args);
  }

  // ----- backends whose hook cannot read the arguments -----

  // RECORD: the arguments were not read, so they match nothing until the
  // test says IgnoreArg(s).
  void MarkArgsUnknown() { MarkImpl(std::make_index_sequence<kArity>{}); }
  bool RunsOriginal() const { return action_ == ActionKind::kCallOriginal; }
  // Whether PerformWithoutArgs() has an answer of its own; if not it falls
  // back on Nothing(), which needs a value it can make up.
  bool AnswersWithoutArgs() const {
    return action_ == ActionKind::kReturn || action_ == ActionKind::kThrow ||
           (action_ == ActionKind::kInvoke && kCount == 0);
  }
  // Whether Nothing() can make up a value of the return type.
  static constexpr bool kHasNothing =
      std::is_void_v<R> || (!std::is_reference_v<R> && std::is_default_constructible_v<R>);
  static std::string NoValueMessage(const Registration* reg) {
    return "MockItNow: no return value is set for " + reg->name + ", which returns " +
           DeclaredTypeName<R>() +
           " (a reference or a type without a default constructor): use "
           "EXPECT_RETURN(call, value) or Return(value)";
  }
  // Spies count the call; their arguments stay empty ("not captured").
  void CountWithoutArgs() {
    if (capture_) captured_.emplace_back();
  }
  R PerformWithoutArgs() {
    if (!outs_.empty()) {
      Usage("writing out-parameters of " + reg_->name + " " + NoArgsReason(reg_) +
            "; nothing was written");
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
          Usage("Invoke() on " + reg_->name + " " + NoArgsReason(reg_) +
                "; the callable was not run");
          return Nothing(reg_);
        }
      case ActionKind::kReturn:
        if constexpr (!std::is_void_v<R>) return TakeReturn();
        return Nothing(reg_);
      case ActionKind::kCallOriginal:  // decided in the hook; not reached
      case ActionKind::kNone:
        break;
    }
    return Nothing(reg_);
  }

  static R CallThrough(Registration* reg, ArgsRef& args) {
    using Fn = typename ConvFn<C, R, P...>::type;
    Fn body = reinterpret_cast<Fn>(const_cast<unsigned char*>(reg->site));
    UnguardScope unguard;
    RunningScope running(reg);
    // A hook inside the body (site == entry) would take this call again.
    if (reg->site == reg->entry) TS().bypass = reg->entry;
    return std::apply([&](auto&... a) -> R { return body(static_cast<P&&>(a)...); },
                      args);
  }

  // What a call returns when nothing says what to return. Where no value
  // can be made up (a reference, a type without a default constructor), the
  // real function runs, and the failure says so: throwing instead would end
  // the program when the call is made from a destructor or a noexcept
  // function. A backend that cannot read the arguments (`args` null) has
  // nothing to call the real function with: its hook asks kHasNothing and
  // AnswersWithoutArgs() first and lets the body run (Trampoline::Decide),
  // so the throw below is never reached from it.
  static R Nothing(Registration* reg, ArgsRef* args = nullptr) {
    if constexpr (std::is_void_v<R>) {
      (void)reg;
      (void)args;
      return;
    } else if constexpr (kHasNothing) {
      (void)reg;
      (void)args;
      return R{};
    } else {
      std::string msg = NoValueMessage(reg);
      if (args) {
        reg->session->ReportUsage(msg + "; the real function ran instead",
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
      throw RecordAbort("MockItNow: " + reg->name + " returns " +
                        DeclaredTypeName<R>() +
                        ", which a RECORD call cannot make up: record it with "
                        "EXPECT_RETURN(call, value)");
    }
  }

 private:
  void Usage(const std::string& msg) { ReportUsage(msg); }
  bool CheckIndex(std::size_t index, const char* what) {
    if (index < kArity) return true;
    Usage(std::string(what) + "(" + std::to_string(index) + "): " + reg_->name +
          " has " + std::to_string(kArity) + " argument(s), numbered from 0");
    return false;
  }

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
      std::get<I + kSelf>(matchers_).SetAny();  // an out-argument is not matched
      Registration* reg = reg_;
      std::size_t index = I;
      outs_.push_back([v = std::move(v), reg, index, this](ArgsRef& a) {
        if constexpr (kOutPointer<T>) {
          auto* p = std::get<I + kSelf>(a);
          if (!p) {
            reg->session->ReportUsage(
                "MockItNow: out-parameter " + std::to_string(index) + " of " +
                    reg->name + " is null in this call; nothing was written",
                loc_.file.c_str(), loc_.line);
            return;
          }
          *p = v;
        } else {
          (void)reg;  // only the pointer case reports a null
          (void)index;
          (void)this;
          std::get<I + kSelf>(a) = v;
        }
      });
    }
  }

  template <class... Ms, std::size_t... Is>
  void WithImpl(std::index_sequence<Is...>, Ms&&... ms) {
    (SetMatcher<Is>(std::forward<Ms>(ms)), ...);
  }
  template <std::size_t I, class Mm>
  void SetMatcher(Mm&& m) {
    using D = Decay<Param<I>>;
    auto& matcher = std::get<I + kSelf>(matchers_);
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
                     std::get<Is>(a), Is >= kSelf ? Is - kSelf : kThisIndex, reg_, why)),
     ...);
    return ok;
  }
  template <std::size_t... Is>
  bool MatchesWithoutArgs(std::string* why, std::index_sequence<Is...>) const {
    (void)why;
    bool ok = true;  // stop at the first argument that must be matched
    ((ok = ok && std::get<Is>(matchers_).MatchesUnread(
                     Is >= kSelf ? Is - kSelf : kThisIndex, reg_, why)),
     ...);
    return ok;
  }
  template <std::size_t... Is>
  void MarkImpl(std::index_sequence<Is...>) {
    (std::get<Is + kSelf>(matchers_).SetUnknown(), ...);
  }
  template <std::size_t... Is>
  void DescribeImpl(std::string& s, std::index_sequence<Is...>) const {
    bool first = true;
    ((Is >= kSelf ? (s += first ? "" : ", ", first = false,
                     s += std::get<Is>(matchers_).Describe(), 0)
                  : 0),
     ...);
  }
  template <std::size_t... Is>
  static void PrintImpl(const ArgsRef& a, std::string& s, std::index_sequence<Is...>) {
    ((s += (Is ? ", " : ""), s += PrintValue(std::get<Is + kSelf>(a))), ...);
  }
  template <std::size_t... Is>
  void CaptureImpl(ArgsRef& a, Session* s, std::index_sequence<Is...>) {
    (void)a;
    (void)s;
    (CaptureOne<Is>(std::get<Is + kSelf>(a), s), ...);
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
        Usage("MockItNow::That() was given to one of several parameters of " +
              reg_->name + " taken by value as " + TypeName<D>() +
              ", and which one cannot be told (a value of that type cannot be "
              "marked): match them with MOCKITNOW_EXPECT_CALL(...).With(...) or "
              "LAST_CALL().MatchArg(index, ...)");
        return true;
      }
    }
    if (!slot) return false;
    using Fn = std::function<bool(const D&, std::string*)>;
    const Fn& fn = *static_cast<const Fn*>(slot->Matcher());
    std::get<I + kSelf>(matchers_).SetBound({fn, slot->Description(), slot->Foreign()});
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
      std::get<I + kSelf>(matchers_).SetValue(static_cast<const D&>(arg));
    } else if constexpr (!std::is_lvalue_reference_v<T>) {
      std::get<I + kSelf>(matchers_).SetValue(std::move(arg));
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
  internal::ReturnHolder<R> ret_;
  std::vector<std::function<void(ArgsRef&)>> outs_;
  std::function<R(ArgsRef&)> invoke_;
  bool capture_ = false;
  bool at_least_ = false, at_most_ = false;
  std::vector<Captured> captured_;
};

// The function the thunk jumps to, Call (from ConvEntry): same signature and
// calling convention as the mocked function.
template <CallConv C, bool M, class R, class... P>
struct Trampoline : ConvEntry<C, Trampoline<C, M, R, P...>, R, P...> {
  using E = TypedExpectation<C, M, R, P...>;

  static ThreadState::Handoff TakeCurrent() { return PopHandoff(TS()); }

  static R Handle(ThreadState::Handoff h, std::remove_reference_t<P>&... p) {
    Registration* reg = h.reg;
    PinScope pin(h.pin);  // a call from another thread: held to the end
    GuardScope guard;
    typename E::ArgsRef args(p...);
    Session* s = reg->session;
    std::unique_lock<std::recursive_mutex> lock(s->mutex, std::defer_lock);
    if (s->intercept_all_threads) lock.lock();
    if (s->phase == Phase::kRecord) {
      auto e = std::make_unique<E>(reg);
      E* raw = e.get();
      s->AddRecorded(std::move(e));  // first: it gives the call its location
      raw->CaptureRecorded(args, s);
      return E::RecordResult(reg);
    }
    ++reg->calls;
    ExpectationBase* chosen = s->Select(reg, &args, &E::PrintArgs);
    if (!chosen) return E::Nothing(reg, &args);
    return static_cast<E*>(chosen)->Perform(args);
  }

  // Backends whose hook cannot read the arguments: the hook asks Decide
  // (0 = run the real body, 1 = resume the caller in Finish, which has the
  // return type of the mocked function, so the compiler returns the value).
  static int Decide(Registration* reg) {
    ThreadState& ts = TS();
    ts.no_args = {};
    ts.no_args.reg = reg;
    ts.no_args.pin = TakePin();  // released by Finish, or here for 0
    try {
      GuardScope guard;
      Session* s = reg->session;
      std::unique_lock<std::recursive_mutex> lock(s->mutex, std::defer_lock);
      if (s->intercept_all_threads) lock.lock();
      if (s->phase == Phase::kRecord) {
        auto e = std::make_unique<E>(reg);
        e->MarkArgsUnknown();
        s->AddRecorded(std::move(e));
        ts.no_args.record = true;
        return 1;
      }
      ++reg->calls;
      E* chosen = static_cast<E*>(s->Select(reg, nullptr, &E::PrintArgs));
      if (chosen && chosen->RunsOriginal()) {
        chosen->CountWithoutArgs();
        PinScope done(ts.no_args.pin);
        ts.no_args.pin = nullptr;
        return 0;
      }
      if constexpr (!E::kHasNothing) {
        // No value to return and no arguments to call the body with from
        // here: the hook lets the body run, which is the real function
        // (throwing would end the program in a destructor or noexcept code).
        if (!chosen || !chosen->AnswersWithoutArgs()) {
          if (chosen) chosen->CountWithoutArgs();
          s->ReportUsage(E::NoValueMessage(reg) + "; the real function ran instead",
                         reg->loc.file.c_str(), reg->loc.line);
          PinScope done(ts.no_args.pin);
          ts.no_args.pin = nullptr;
          return 0;
        }
      }
      ts.no_args.chosen = chosen;
    } catch (...) {
      ts.no_args.error = std::current_exception();
    }
    return 1;
  }
  static R Finish() {
    ThreadState& ts = TS();
    ThreadState::NoArgsCall call = std::move(ts.no_args);
    ts.no_args = {};
    // The hook raised the guard for the way here (cyg-x86.cpp, Enter): a
    // signal handler's mocked call could otherwise overwrite ts.no_args.
    ts.guard = false;
    PinScope pin(call.pin);
    GuardScope guard;
    if (call.error) std::rethrow_exception(call.error);
    if (call.record) return E::RecordResult(call.reg);
    if (!call.chosen) return E::Nothing(call.reg);
    return static_cast<E*>(call.chosen)->PerformWithoutArgs();
  }

  // The same backends where the hook could read the arguments (debug
  // information): it left each parameter's object in ts.args_call and
  // resumed the caller here, so this runs as if the caller had called Call.
  static R FinishWithArgs() {
    return FinishWithArgsImpl(std::make_index_sequence<sizeof...(P)>{});
  }
  template <std::size_t... Is>
  static R FinishWithArgsImpl(std::index_sequence<Is...>) {
    // Copied first: an Invoke() or call-through may mock another call.
    ArgsCall& from = TS().args_call;
    Registration* reg = from.reg;
    from.reg = nullptr;
    alignas(16) unsigned char bytes[ArgBytes() ? ArgBytes() : 1];
    void* ptr[sizeof...(P) ? sizeof...(P) : 1];
    std::memcpy(bytes, from.bytes, std::min(ArgBytes(), sizeof from.bytes));
    // The backend reads no more than kMaxArgs arguments (it refuses such a
    // signature at registration), so neither does this.
    constexpr std::size_t kRead = std::min(sizeof...(P), ArgsCall::kMaxArgs);
    for (std::size_t i = 0; i < kRead; ++i) {
      auto* p = static_cast<unsigned char*>(from.ptr[i]);
      const bool copied = p >= from.bytes && p < from.bytes + sizeof from.bytes;
      ptr[i] = copied ? bytes + (p - from.bytes) : p;
    }
    (void)ptr;
    const ThreadState::Handoff handoff{reg, TakePin()};
    // Taken: the guard the hook raised for the way here comes down (see Finish).
    TS().guard = false;
    return Handle(handoff, *static_cast<std::remove_reference_t<P>*>(ptr[Is])...);
  }

  // How FinishWithArgs wants each parameter; the backend copies kValue ones
  // into ArgsCall::bytes in this order, each aligned.
  template <class T>
  static constexpr ArgSpec SpecOf() {
    using D = Decay<T>;
    if constexpr (std::is_reference_v<T>) {
      return {ArgSpec::kReference, sizeof(void*), alignof(void*)};
    } else if constexpr (std::is_class_v<D> || std::is_union_v<D>) {
      // Itanium C++ ABI: non-trivial for the purposes of calls.
      constexpr bool indirect =
          !std::is_trivially_destructible_v<D> ||
          !(std::is_trivially_copy_constructible_v<D> ||
            std::is_trivially_move_constructible_v<D>);
      return {indirect ? ArgSpec::kIndirect : ArgSpec::kValue, sizeof(D), alignof(D)};
    } else {
      return {ArgSpec::kValue, sizeof(D), alignof(D)};
    }
  }
  static constexpr ArgSpec kSpecs[sizeof...(P) ? sizeof...(P) : 1] = {SpecOf<P>()...};
  static constexpr std::size_t ArgBytes() {
    std::size_t n = 0;
    for (std::size_t i = 0; i < sizeof...(P); ++i) {
      if (kSpecs[i].kind != ArgSpec::kValue) continue;
      n = (n + kSpecs[i].align - 1) / kSpecs[i].align * kSpecs[i].align + kSpecs[i].size;
    }
    return n;
  }
};

// What MockItNow needs to know about a function pointer type.
template <class F>
struct FnTraits {
  static constexpr bool kSupported = false;
  static constexpr CallConv kConv = CallConv::kDefault;
};

#define MOCKITNOW_FREE_TRAITS_(CONV, ATTR, NOEXCEPT, IS_NOEXCEPT)            \
  template <class R, class... A>                                             \
  struct FnTraits<R(ATTR*)(A...) NOEXCEPT> {                                 \
    static constexpr bool kSupported = true;                                 \
    static constexpr CallConv kConv = CallConv::CONV;                        \
    static constexpr bool kMember = false;                                   \
    static constexpr bool kNoexcept = IS_NOEXCEPT;                           \
    static constexpr bool kConst = false;                                    \
    using Class = void;                                                      \
    using Ret = R;                                                           \
    using UserSig = R(A...);                                                 \
    using T = Trampoline<CallConv::CONV, false, R, A...>;                    \
    static constexpr std::size_t kArity = sizeof...(A);                      \
  };
#define MOCKITNOW_FREE_TRAITS_ALL_(CONV, ATTR)                               \
  MOCKITNOW_FREE_TRAITS_(CONV, ATTR, , false)                                \
  MOCKITNOW_FREE_TRAITS_(CONV, ATTR, noexcept, true)
MOCKITNOW_FREE_TRAITS_ALL_(kDefault, )
MOCKITNOW_FOR_EACH_CALLCONV_(MOCKITNOW_FREE_TRAITS_ALL_)
#undef MOCKITNOW_FREE_TRAITS_ALL_
#undef MOCKITNOW_FREE_TRAITS_

// Variadic functions cannot be mocked (clang drops fastcall/stdcall on them).
template <class R, class... A>
struct FnTraits<R (*)(A..., ...)> : FnTraits<void> {
  static constexpr bool kVariadic = true;
};
template <class R, class... A>
struct FnTraits<R (*)(A..., ...) noexcept> : FnTraits<void> {
  static constexpr bool kVariadic = true;
};

#define MOCKITNOW_MEMBER_TRAITS_(CONV, ATTR, QUALS, CONSTNESS, IS_CONST,    \
                                 IS_NOEXCEPT)                                \
  template <class R, class C, class... A>                                    \
  struct FnTraits<R (ATTR C::*)(A...) QUALS> {                               \
    static constexpr bool kSupported = true;                                 \
    static constexpr CallConv kConv = CallConv::CONV;                        \
    static constexpr bool kMember = true;                                    \
    static constexpr bool kNoexcept = IS_NOEXCEPT;                           \
    static constexpr bool kConst = IS_CONST;                                 \
    using Class = C;                                                         \
    using Ret = R;                                                           \
    using UserSig = R(A...);                                                 \
    using T = Trampoline<CallConv::CONV, true, R, CONSTNESS C*, A...>;       \
    static constexpr std::size_t kArity = sizeof...(A);                      \
  };
#define MOCKITNOW_MEMBER_TRAITS_ALL_(CONV, ATTR)                             \
  MOCKITNOW_MEMBER_TRAITS_(CONV, ATTR, , , false, false)                     \
  MOCKITNOW_MEMBER_TRAITS_(CONV, ATTR, const, const, true, false)            \
  MOCKITNOW_MEMBER_TRAITS_(CONV, ATTR, &, , false, false)                    \
  MOCKITNOW_MEMBER_TRAITS_(CONV, ATTR, const&, const, true, false)           \
  MOCKITNOW_MEMBER_TRAITS_(CONV, ATTR, &&, , false, false)                   \
  MOCKITNOW_MEMBER_TRAITS_(CONV, ATTR, const&&, const, true, false)          \
  MOCKITNOW_MEMBER_TRAITS_(CONV, ATTR, noexcept, , false, true)              \
  MOCKITNOW_MEMBER_TRAITS_(CONV, ATTR, const noexcept, const, true, true)    \
  MOCKITNOW_MEMBER_TRAITS_(CONV, ATTR, & noexcept, , false, true)            \
  MOCKITNOW_MEMBER_TRAITS_(CONV, ATTR, const& noexcept, const, true, true)
MOCKITNOW_MEMBER_TRAITS_ALL_(kDefault, )
MOCKITNOW_FOR_EACH_CALLCONV_(MOCKITNOW_MEMBER_TRAITS_ALL_)
#undef MOCKITNOW_MEMBER_TRAITS_ALL_
#undef MOCKITNOW_MEMBER_TRAITS_

template <class F>
std::string PrettyParams() {
  using Tr = FnTraits<F>;
  std::string s = ParamsOf(Prettify(Demangle(typeid(typename Tr::UserSig).name())));
  if (Tr::kConst) s += " const";
  return s;
}

// sizeof(T) if T, taken by value, is a GCC vector type (neither scalar,
// class, union nor array), else 0.
template <class T>
constexpr std::size_t VectorBytes() {
  using U = std::remove_cv_t<T>;
  if constexpr (std::is_void_v<U> || std::is_reference_v<T> || std::is_scalar_v<U> ||
                std::is_class_v<U> || std::is_union_v<U> || std::is_array_v<U> ||
                std::is_function_v<U>) {
    return 0;
  } else {
    return sizeof(U);
  }
}
template <class R, class... A>
constexpr std::size_t MaxVectorBytes(R (*)(A...)) {
  std::size_t m = VectorBytes<R>();
  ((m = VectorBytes<A>() > m ? VectorBytes<A>() : m), ...);
  return m;
}

// CC is only there to be mangled: clang 14 gives regparm/thiscall and
// default-convention instantiations the same symbol (see callconv.h).
template <class F, CallConv CC = FnTraits<F>::kConv>
SignatureInfo MakeSignatureInfo() {
  using Tr = FnTraits<F>;
  SignatureInfo info;
  info.signature = &typeid(F);
  info.target = reinterpret_cast<void*>(&Tr::T::Call);
  info.is_noexcept = Tr::kNoexcept;
  info.is_member = Tr::kMember;
  info.arity = Tr::kArity;
  info.pretty_params = &PrettyParams<F>;
  using R = typename Tr::Ret;
  using Referred = std::remove_reference_t<R>;
  // typeid of a reference to an incomplete type is ill-formed; a pointer's is not.
  info.ret_type = &typeid(std::conditional_t<
                          std::is_reference_v<R> && !IsComplete<Referred>::value,
                          Referred*, R>);
  if constexpr (std::is_void_v<R>) {
    info.ret_size = 0;
    info.ret_is_class = false;
    info.ret_trivially_copyable = true;
  } else if constexpr (std::is_reference_v<R>) {
    info.ret_size = sizeof(void*);  // an address, whatever it refers to
    info.ret_is_class = false;
    info.ret_trivially_copyable = true;
  } else {
    info.ret_size = sizeof(R);
    info.ret_is_class = std::is_class_v<R> || std::is_union_v<R>;
    info.ret_trivially_copyable = std::is_trivially_copyable_v<R>;
  }
  info.max_vector_size =
      MaxVectorBytes(static_cast<typename Tr::UserSig*>(nullptr));
  info.register_args = (Tr::kArity > 0 || Tr::kMember) &&
                       (CC == CallConv::kRegparm1 || CC == CallConv::kRegparm2 ||
                        CC == CallConv::kRegparm3 || CC == CallConv::kFastcall ||
                        CC == CallConv::kThiscall);
  info.no_args_decide = &Tr::T::Decide;
  info.no_args_target = reinterpret_cast<void*>(&Tr::T::Finish);
  info.arg_specs = Tr::T::kSpecs;
  info.arg_count = Tr::kArity + (Tr::kMember ? 1 : 0);
  info.args_target = reinterpret_cast<void*>(&Tr::T::FinishWithArgs);
  return info;
}

// Resolves a pointer-to-member to the address of the code it names.
// Itanium ABI: {ptr, adj}; ptr odd = virtual (vtable offset + 1).
const void* ResolveVirtual(const std::type_info& cls, std::size_t vtable_offset,
                           const void* object, std::string* error);

template <class F>
const void* CodeAddress(F fn, const void* object, std::string* error) {
  if constexpr (std::is_member_function_pointer_v<F>) {
    static_assert(sizeof(F) == 2 * sizeof(void*), "unexpected member pointer ABI");
    std::uintptr_t words[2];
    std::memcpy(words, &fn, sizeof words);
    if (words[1] != 0) {
      *error = "the member pointer adjusts `this` (a base-class member seen "
               "through a derived class); register it through the class that "
               "declares it";
      return nullptr;
    }
    if (words[0] & 1) {
      return ResolveVirtual(typeid(typename FnTraits<F>::Class), words[0] - 1, object,
                            error);
    }
    return reinterpret_cast<const void*>(words[0]);
  } else {
    (void)object;
    (void)error;
    return reinterpret_cast<const void*>(fn);
  }
}

}  // namespace internal
}  // namespace MockItNow

#endif  // MOCKITNOW_INTERNAL_TYPED_H_
