// How argument values are kept and compared: which types can be stored,
// equality (C strings by content, floating point by bits, vectors by lanes),
// out-parameter kinds, and a run-time index into a parameter pack.
// Users must not use this header directly.
#ifndef MOCKITNOW_INTERNAL_VALUES_H_
#define MOCKITNOW_INTERNAL_VALUES_H_

#include <complex>
#include <cstring>
#include <limits>
#include <optional>
#include <type_traits>
#include <utility>
#include <variant>

#include "MockItNow/internal/printer.h"

namespace MockItNow {
namespace internal {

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

}  // namespace internal
}  // namespace MockItNow

#endif  // MOCKITNOW_INTERNAL_VALUES_H_
