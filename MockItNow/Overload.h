// MockItNow::Overload<Sig>(fn): picks one function of an overload set by
// its signature, with a sentence instead of a template error when no member
// of the set has it; REGISTER_OVERLOAD is written with it. Also what
// Register() refuses at compile time (variadic functions, other callables).
#ifndef MOCKITNOW_OVERLOAD_H_
#define MOCKITNOW_OVERLOAD_H_

#include <type_traits>

#include "MockItNow/internal/fn_traits.h"

namespace MockItNow {

namespace internal {
template <class T>
struct Identity {
  using type = T;
};
template <class F>
struct MemberClass {};
template <class Sig, class C>
struct MemberClass<Sig C::*> {
  using type = C;
};
// Whether F, one function, is what Overload<Sig> asks for (up to the
// conversions that overload selection itself allows, such as dropping
// noexcept).
template <class Sig, class F, class = void>
struct FitsOverload : std::is_convertible<F, Sig*> {};
template <class Sig, class F>
struct FitsOverload<Sig, F, std::enable_if_t<std::is_member_function_pointer_v<Sig>>>
    : std::is_convertible<F, Sig> {};
template <class Sig, class F>
struct FitsOverload<Sig, F,
                    std::enable_if_t<!std::is_member_function_pointer_v<Sig> &&
                                     std::is_member_function_pointer_v<F>>>
    : std::is_convertible<F, Sig MemberClass<F>::type::*> {};
template <class>
constexpr bool kNever = false;
// What REGISTER, SPY and MOCKITNOW_EXPECT_CALL give back for something that is
// not a mockable function: the type's only use is to say why, in words, as
// the first error (the real handle types would fail first, deep inside).
template <class F>
struct Unmockable {
  using P = std::remove_cv_t<std::remove_pointer_t<F>>;
  static constexpr bool kFunction =
      std::is_function_v<P> || std::is_member_function_pointer_v<F>;
  static constexpr bool kObject = std::is_pointer_v<F> && std::is_class_v<P>;
  static_assert(!kFunction,
                "MockItNow: a variadic function (one declared with ...) cannot be "
                "mocked: its arguments have no types to check or replay. Mock the "
                "function that calls it, or a non-variadic wrapper");
  static_assert(!kObject,
                "MockItNow: a lambda, std::function or other function object is not "
                "a function with an entry to hook: register the function it calls "
                "(or the member function, &Class::operator())");
  static_assert(!std::is_member_object_pointer_v<F>,
                "MockItNow: this names a data member, not a function: only functions "
                "and member functions can be mocked");
  static_assert(kFunction || kObject || std::is_member_object_pointer_v<F>,
                "MockItNow: this is not a function or a member function: REGISTER, "
                "SPY and MOCKITNOW_EXPECT_CALL take the function's name");
};
template <class F, bool = FnTraits<F>::kSupported>
struct HandlesOf {
  using Registered = Unmockable<F>;
  using Expectation = Unmockable<F>;
  using Spy = Unmockable<F>;
};
template <class Sig>
struct NoSuchOverload {
  static_assert(kNever<Sig>,
                "MockItNow: the function has no overload with the signature asked "
                "for (the Sig of NoSuchOverload<Sig> in this error); write it as "
                "declared, e.g. int(int) const or int(int) noexcept");
};
}  // namespace internal

// Selects one overload by signature: a function type (members: with their
// const, ref and noexcept qualifiers), or a member-function-pointer type.
//
//   REGISTER_OVERLOAD(int(int), Parse);             // free or static function
//   REGISTER_OVERLOAD(bool(int) const, Stock::Has); // member function
//   REGISTER_OVERLOAD(int (Codec::*)(int), Codec::Put);  // any member set
//
// The class must be written in the signature when a member's overload set
// also holds a member template: the language deduces no class from a set
// with a template in it, and only a complete target type resolves it.
template <class Sig>
Sig* Overload(Sig* fn) {
  return fn;
}
template <class Sig, class C>
Sig C::*Overload(Sig C::*fn) {
  return fn;
}
template <class MemberPtr,
          class = std::enable_if_t<std::is_member_function_pointer_v<MemberPtr>>>
MemberPtr Overload(typename internal::Identity<MemberPtr>::type fn) {
  return fn;
}
// One function (not a set) of another signature: say so in words.
template <class Sig, class F,
          class = std::enable_if_t<!internal::FitsOverload<Sig, F>::value>>
internal::NoSuchOverload<Sig> Overload(F) {
  return {};
}

}  // namespace MockItNow

#endif  // MOCKITNOW_OVERLOAD_H_
