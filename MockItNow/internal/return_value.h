// Values given to Return, SetArg and Out, and what a call returns: which
// values a return type takes, where a returned value or reference is held,
// and the checks that refuse a value that would change on the way (2.9 into
// an int, -1 into an unsigned), including values that come type-erased.
// Users must not use this header directly.
#ifndef MOCKITNOW_INTERNAL_RETURN_VALUE_H_
#define MOCKITNOW_INTERNAL_RETURN_VALUE_H_

#include <any>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <typeinfo>
#include <utility>

#include "MockItNow/internal/printer.h"
#include "MockItNow/internal/values.h"

namespace MockItNow {
namespace internal {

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

// x as a T in memory. i386's x87 unit keeps a float or double at 80 bits
// in its registers even across a cast (gcc before 13 has no
// -fexcess-precision=standard for C++), so 2147483647 cast to float still
// compares equal to 2147483647 at -O2; the store is what rounds it.
template <class T>
T RoundedTo(T x) {
  if constexpr (std::is_floating_point_v<T>) {
    volatile T stored = x;
    return stored;
  } else {
    return x;
  }
}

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
    const T t = RoundedTo<T>(static_cast<T>(v));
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
    return Cat({"the value ", PrintValue(v), " (", TypeName<V>(), ") ",
                defined ? "would become " : "does not fit in ",
                defined ? PrintValue(static_cast<T>(v)) : std::string(), defined ? " as " : "",
                TypeName<T>(), ", ", target,
                ": give a value of that type (a cast says the change is meant)"});
  }
}

// What is wrong with giving v where a T is wanted: empty when v keeps its
// value as a T, else the sentence LossText makes. Every place that takes a
// value (Return, EXPECT_RETURN, SetArg, SetOut, Out) refuses it with this.
template <class T, class V>
std::string LossOf(const V& v, const std::string& target) {
  if (KeepsValue<T>(v)) return std::string();
  return LossText<T>(v, target);
}

// An arithmetic value of one of the common types (int, unsigned, long,
// unsigned long, long long, unsigned long long, double, float, bool, char)
// read out of a std::any, kept exactly: an integer as its 64-bit value, a
// float or double as a double (a float widens exactly), with the type it
// came as. What AnyToArithmetic<T> judges, so that each T instantiates one
// judgement instead of one per type a value can come as. (names.cpp)
struct ErasedNumber {
  enum Kind : unsigned char { kSigned, kUnsigned, kFloating } kind = kSigned;
  std::int64_t i = 0;     // kSigned
  std::uint64_t u = 0;    // kUnsigned (bool too)
  double f = 0;           // kFloating
  int digits = 0;         // std::numeric_limits<type>::digits, for an integer
  // The type it came as. An enumerator, not a std::type_info: comparing
  // type_infos out of line breaks clang's links against mingw's libstdc++
  // (its inline operator== collides with the library's own).
  enum Type : unsigned char {
    kInt, kUnsignedInt, kLong, kUnsignedLong, kLongLong, kUnsignedLongLong,
    kDouble, kFloat, kBool, kChar, kOther
  } type = kOther;
};

// The ErasedNumber::Type of T; kOther for a type ReadNumber does not read.
template <class T>
constexpr ErasedNumber::Type ErasedTypeOf() {
  using E = ErasedNumber;
  if constexpr (std::is_same_v<T, int>) return E::kInt;
  else if constexpr (std::is_same_v<T, unsigned>) return E::kUnsignedInt;
  else if constexpr (std::is_same_v<T, long>) return E::kLong;
  else if constexpr (std::is_same_v<T, unsigned long>) return E::kUnsignedLong;
  else if constexpr (std::is_same_v<T, long long>) return E::kLongLong;
  else if constexpr (std::is_same_v<T, unsigned long long>) return E::kUnsignedLongLong;
  else if constexpr (std::is_same_v<T, double>) return E::kDouble;
  else if constexpr (std::is_same_v<T, float>) return E::kFloat;
  else if constexpr (std::is_same_v<T, bool>) return E::kBool;
  else if constexpr (std::is_same_v<T, char>) return E::kChar;
  else return E::kOther;
}
// False if `a` holds none of the common arithmetic types.
bool ReadNumber(const std::any& a, ErasedNumber* n);
// "the value 2.9 (double) ", as LossText begins for the type it came as.
std::string NumberText(const ErasedNumber& n);

// n converted to T as static_cast from the type it came as would.
template <class T>
T NumberAs(const ErasedNumber& n) {
  switch (n.kind) {
    case ErasedNumber::kSigned:
      return static_cast<T>(n.i);
    case ErasedNumber::kUnsigned:
      return static_cast<T>(n.u);
    case ErasedNumber::kFloating:
      break;
  }
  return static_cast<T>(n.f);
}

// KeepsValue<T>(v) for the value n stands for, case by case as there.
template <class T>
bool NumberKeepsValue(const ErasedNumber& n) {
  if (n.type == ErasedTypeOf<T>() || n.type == ErasedNumber::kBool) return true;
  if constexpr (std::is_same_v<T, bool>) {
    return n.kind == ErasedNumber::kFloating ? (n.f == 0 || n.f == 1)
           : n.kind == ErasedNumber::kSigned ? (n.i == 0 || n.i == 1)
                                             : n.u <= 1;
  } else if constexpr (std::is_floating_point_v<T>) {
    if (n.kind == ErasedNumber::kFloating)  // a float into T always keeps it
      return n.type == ErasedNumber::kFloat || sizeof(T) >= sizeof(double) ||
             ConversionDefined<T>(n.f);
    // integer into floating: exact, and back again within the integer's range
    const T t = RoundedTo<T>(NumberAs<T>(n));
    const T lowest = n.kind == ErasedNumber::kSigned ? -std::ldexp(T(1), n.digits) : T(0);
    if (!(t >= lowest && t < std::ldexp(T(1), n.digits))) return false;
    return n.kind == ErasedNumber::kSigned ? static_cast<std::int64_t>(t) == n.i
                                           : static_cast<std::uint64_t>(t) == n.u;
  } else {  // into an integer: the value itself within T's range
    using L = std::numeric_limits<T>;
    switch (n.kind) {
      case ErasedNumber::kFloating:
        return std::trunc(n.f) == n.f && ConversionDefined<T>(n.f);
      case ErasedNumber::kSigned:
        if constexpr (std::is_signed_v<T>)
          return n.i >= static_cast<std::int64_t>(L::lowest()) &&
                 n.i <= static_cast<std::int64_t>(L::max());
        else
          return n.i >= 0 && static_cast<std::uint64_t>(n.i) <= L::max();
      case ErasedNumber::kUnsigned:
        return n.u <= static_cast<std::uint64_t>(L::max());
    }
    return false;
  }
}

// LossOf<T>(v, target) for the value n stands for.
template <class T>
std::string NumberLoss(const ErasedNumber& n, const std::string& target) {
  if (NumberKeepsValue<T>(n)) return std::string();
  const bool defined = n.kind != ErasedNumber::kFloating || ConversionDefined<T>(n.f);
  return Cat({NumberText(n), defined ? "would become " : "does not fit in ",
              defined ? PrintValue(NumberAs<T>(n)) : std::string(), defined ? " as " : "",
              TypeName<T>(), ", ", target,
              ": give a value of that type (a cast says the change is meant)"});
}

// Tries to read an arithmetic value of any common type out of `a` as T. A
// value that T cannot hold unchanged is refused with `*loss` set (the caller
// reports it, naming what receives it as `target`).
template <class T>
bool AnyToArithmetic(const std::any& a, T* out, std::string* loss = nullptr,
                     const std::string& target = std::string()) {
  if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
    ErasedNumber n;
    if (!ReadNumber(a, &n)) return false;
    if constexpr (std::is_arithmetic_v<T>) {
      if (loss && !(*loss = NumberLoss<T>(n, target)).empty()) return false;
    }
    *out = NumberAs<T>(n);
    return true;
  }
  (void)a;
  (void)out;
  (void)loss;
  (void)target;
  return false;
}

// Reads a value of type V out of a type-erased one, as the untyped handle
// (LAST_CALL(), Out slots) gives it: V itself, a C string for a type built
// from one, or an arithmetic value that V holds unchanged. `take` receives
// the V. False when none fits; `*loss` is then set if an arithmetic value
// would have changed (what receives it is `target`).
template <class V, class Take>
bool ConvertErased(const std::any& value, const std::string& target, std::string* loss,
                   Take&& take) {
  if (auto* p = std::any_cast<V>(&value)) {
    take(*p);
    return true;
  }
  if constexpr (std::is_constructible_v<V, const char*>) {
    if (auto* p = std::any_cast<const char*>(&value)) {
      take(V(*p));
      return true;
    }
  }
  if constexpr (std::is_default_constructible_v<V>) {
    V converted{};
    if (AnyToArithmetic<V>(value, &converted, loss, target)) {
      take(converted);
      return true;
    }
  }
  (void)target;
  (void)loss;
  return false;
}

}  // namespace internal
}  // namespace MockItNow

#endif  // MOCKITNOW_INTERNAL_RETURN_VALUE_H_
