// Turns argument and return values into text for failure messages.
//
// A message is only useful if it shows the values: operator<< where the type
// has one, quoted strings, true/false, hex pointers, and otherwise the raw
// bytes (as Google Test does) so that nothing is ever printed as "?".
#ifndef MOCKITNOW_INTERNAL_PRINTER_H_
#define MOCKITNOW_INTERNAL_PRINTER_H_

#include <cstddef>
#include <cstdio>
#include <memory>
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
std::string PrintPointer(const void* p);
// The readable name of a type ("Db*"). For an incomplete class, TypeName
// asks for typeid of a pointer to it, which is valid where typeid of the
// class itself is not.
std::string PrettyTypeName(const std::type_info& type);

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
      std::string s = "\"";
      s.append(v.data(), v.size());
      return s + "\"";
    } else if constexpr (std::is_enum_v<T> && !HasOstream<T>::value) {
      return std::to_string(
          static_cast<long long>(static_cast<std::underlying_type_t<T>>(v)));
    } else if constexpr (std::is_floating_point_v<T>) {
      std::ostringstream os;
      os.precision(std::is_same_v<T, float> ? 9 : 17);
      os << v;
      return os.str();
    } else if constexpr (HasOstream<T>::value) {
      std::ostringstream os;
      os << v;
      return os.str();
    } else {
      return PrintBytes(std::addressof(v), sizeof(T));
    }
  }
};

template <class T, class D>
struct Printer<std::unique_ptr<T, D>> {
  static std::string Print(const std::unique_ptr<T, D>& p) {
    return "unique_ptr " + PrintPointer(p.get());
  }
};

template <class T>
struct Printer<std::shared_ptr<T>> {
  static std::string Print(const std::shared_ptr<T>& p) {
    return "shared_ptr " + PrintPointer(p.get());
  }
};

template <class T>
std::string PrintValue(const T& v) {
  return Printer<std::remove_cv_t<T>>::Print(v);
}

}  // namespace internal
}  // namespace MockItNow

#endif  // MOCKITNOW_INTERNAL_PRINTER_H_
