// Turns argument and return values into text for failure messages.
//
// A message is only useful if it shows the values: operator<< where the type
// has one, quoted strings, true/false, hex pointers, and otherwise the raw
// bytes (as Google Test does) so that nothing is ever printed as "?".
#ifndef MOCKITNOW_INTERNAL_PRINTER_H_
#define MOCKITNOW_INTERNAL_PRINTER_H_

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <typeinfo>
#include <utility>

namespace MockItNow {
namespace internal {

template <class T, class = void>
struct HasOstream : std::false_type {};
template <class T>
struct HasOstream<T, std::void_t<decltype(std::declval<std::ostream&>()
                                          << std::declval<const T&>())>>
    : std::true_type {};

std::string PrintBytes(const void* p, std::size_t n);
std::string PrintCString(const char* s);
// Quoted and escaped (NUL, control characters, bytes that are not UTF-8),
// a long text elided in the middle with its length.
std::string PrintString(const char* data, std::size_t n);
// Where two texts first differ, with a little of each around it.
std::string FirstDifference(const char* a, std::size_t na, const char* b, std::size_t nb);
// A floating-point value's bits in hex (a NaN's payload).
std::string PrintFloatBits(const void* p, std::size_t n);
std::string PrintPointer(const void* p);
// The readable name of a type ("Db*"). For an incomplete class, TypeName
// asks for typeid of a pointer to it, which is valid where typeid of the
// class itself is not.
std::string PrettyTypeName(const std::type_info& type);
// The parts joined, out of line: what every message of the typed layer is
// built with, so that a template instantiated per signature holds one call
// instead of a chain of inlined std::string operator+ (most of its code).
//   Cat({"argument ", std::to_string(i), " is ", PrintValue(v)})
std::string Cat(std::initializer_list<std::string_view> parts);
// "argument 2", or "the object (this)" for index ~0.
std::string ArgumentName(std::size_t index);

// Whether T's definition is visible here (opaque handles are not).
template <class T, class = void>
struct IsComplete : std::false_type {};
template <class T>
struct IsComplete<T, std::void_t<decltype(sizeof(T))>> : std::true_type {};

// The name of T (references dropped, as typeid does), complete or not.
template <class T>
std::string TypeName() {
  using U = std::remove_reference_t<T>;
  if constexpr (IsComplete<U>::value || !(std::is_class_v<U> || std::is_union_v<U>)) {
    return PrettyTypeName(typeid(U));
  } else {
    std::string s = PrettyTypeName(typeid(U*));
    if (!s.empty() && s.back() == '*') s.pop_back();
    return s;
  }
}

// The type as declared, with its cv-qualifiers and reference ("std::string
// const&"), for messages that name a return or parameter type.
template <class T>
std::string DeclaredTypeName() {
  using U = std::remove_reference_t<T>;
  std::string s = TypeName<U>();
  if (std::is_const_v<U>) s += " const";
  if (std::is_volatile_v<U>) s += " volatile";
  if (std::is_lvalue_reference_v<T>) s += "&";
  if (std::is_rvalue_reference_v<T>) s += "&&";
  return s;
}

template <class T>
std::string PrintValue(const T& v);

// A printer of another library for class types. MockItNow/gtest.h
// specialises it with Google Test's universal printer, so that a type
// taught to gtest (PrintTo, operator<<) prints in MockItNow's messages as
// it does in gtest's. A specialisation has value true and
//   static std::string Print(const T&);
template <class T, class = void>
struct ForeignPrinter : std::false_type {};

// Standard containers, pairs, tuples and optionals print by content in the
// shape Google Test gives them ({ 1, 2 }, (1, "a"), (nullopt)).
template <class T, class = void>
struct IsRange : std::false_type {};
template <class T>
struct IsRange<T, std::void_t<decltype(std::begin(std::declval<const T&>()) !=
                                       std::end(std::declval<const T&>())),
                              typename T::value_type>> : std::true_type {};
template <class T>
struct IsTupleLike : std::false_type {};
template <class... A>
struct IsTupleLike<std::tuple<A...>> : std::true_type {};
template <class A, class B>
struct IsTupleLike<std::pair<A, B>> : std::true_type {};

template <class T>
std::string PrintRange(const T& r) {
  std::string s = "{";
  std::size_t n = 0;
  for (const auto& e : r) {
    if (n == 32) {  // as Google Test: a long container is cut
      s += ", ...";
      break;
    }
    s += n++ ? ", " : " ";
    s += PrintValue(e);
  }
  return s + (n ? " }" : "}");
}
template <class T>
std::string PrintTuple(const T& t) {
  std::string s = "(";
  std::apply(
      [&](const auto&... e) {
        std::size_t i = 0;
        ((s += i++ ? ", " : "", s += PrintValue(e)), ...);
      },
      t);
  return s + ")";
}
template <class P>
std::string PrintSmart(const P& p) {
  if (!p) return "(nullptr)";
  using E = typename P::element_type;
  if constexpr (IsComplete<E>::value && !std::is_void_v<E> && !std::is_array_v<E>)
    return "(ptr = " + PrintPointer(p.get()) + ", value = " + PrintValue(*p) + ")";
  else
    return "(" + PrintPointer(static_cast<const void*>(p.get())) + ")";
}

template <class T>
struct Printer {
  static std::string Print(const T& v) {
    if constexpr (!IsComplete<T>::value) {
      // A reference to an opaque handle: only its address can be shown.
      return TypeName<T>() + " at " + PrintPointer(std::addressof(v));
    } else if constexpr (std::is_same_v<T, bool>) {
      return v ? "true" : "false";
    } else if constexpr (std::is_same_v<T, char> ||
                         std::is_same_v<T, signed char> ||
                         std::is_same_v<T, unsigned char>) {
      char buf[32];
      if (v >= 32 && v < 127)
        std::snprintf(buf, sizeof buf, "'%c' (%d)", static_cast<char>(v),
                      static_cast<int>(v));
      else
        std::snprintf(buf, sizeof buf, "%d", static_cast<int>(v));
      return buf;
    } else if constexpr (std::is_same_v<T, std::nullptr_t>) {
      return "nullptr";
    } else if constexpr (std::is_pointer_v<T>) {
      using P = std::remove_cv_t<std::remove_pointer_t<T>>;
      if constexpr (std::is_same_v<P, char>)
        return PrintCString(v);
      else if constexpr (std::is_function_v<P>)
        return PrintPointer(reinterpret_cast<const void*>(v));
      else  // the type tells an opaque handle from another pointer
        return PrintPointer(static_cast<const void*>(v)) + " (" +
               PrettyTypeName(typeid(T)) + ")";
    } else if constexpr (std::is_same_v<T, std::string> ||
                         std::is_same_v<T, std::string_view>) {
      return PrintString(v.data(), v.size());
    } else if constexpr (std::is_enum_v<T> && !HasOstream<T>::value) {
      return std::to_string(
          static_cast<long long>(static_cast<std::underlying_type_t<T>>(v)));
    } else if constexpr (std::is_floating_point_v<T>) {
      // Every NaN prints as "nan": its bits tell two NaNs apart.
      if (v != v)
        return std::string(std::signbit(v) ? "-nan (" : "nan (") +
               PrintFloatBits(&v, std::numeric_limits<T>::digits == 64 ? 10 : sizeof(T)) +
               ")";
      std::ostringstream os;
      os.precision(std::is_same_v<T, float> ? 9 : 17);
      os << v;
      return os.str();
    } else if constexpr (HasOstream<T>::value) {
      std::ostringstream os;
      os << v;
      return os.str();
    } else if constexpr (IsRange<T>::value) {
      return PrintRange(v);
    } else if constexpr (IsTupleLike<T>::value) {
      return PrintTuple(v);
    } else {
      return PrintBytes(std::addressof(v), sizeof(T));
    }
  }
};

template <class T, class D>
struct Printer<std::unique_ptr<T, D>> {
  static std::string Print(const std::unique_ptr<T, D>& p) {
    return PrintSmart(p);
  }
};

template <class T>
struct Printer<std::shared_ptr<T>> {
  static std::string Print(const std::shared_ptr<T>& p) {
    return PrintSmart(p);
  }
};

template <class T>
struct Printer<std::optional<T>> {
  static std::string Print(const std::optional<T>& o) {
    return o ? "(" + PrintValue(*o) + ")" : "(nullopt)";
  }
};

// Every value prints through here: a class type another library prints
// (ForeignPrinter) goes there, whatever Printer specialisation would have
// taken it; strings keep MockItNow's form (escaped, elided).
template <class T>
std::string PrintValue(const T& v) {
  using U = std::remove_cv_t<T>;
  if constexpr (std::is_class_v<U> && !std::is_same_v<U, std::string> &&
                !std::is_same_v<U, std::string_view> && ForeignPrinter<U>::value)
    return ForeignPrinter<U>::Print(v);
  else
    return Printer<U>::Print(v);
}

}  // namespace internal
}  // namespace MockItNow

#endif  // MOCKITNOW_INTERNAL_PRINTER_H_
