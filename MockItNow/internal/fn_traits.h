// What MockItNow reads off a function pointer type (FnTraits), and the
// calling conventions a trampoline can be declared with.
//
// Calling conventions: the trampoline must be called exactly as the mocked
// function is, so a function declared regparm, fastcall, stdcall or thiscall
// gets a trampoline (and a call-through pointer) with the same attribute.
//
// How the attribute travels (measured with gcc 12 and clang 14, -m32):
//  - both keep it in a deduced function-pointer type and select partial
//    specializations on `R (__attribute__((fastcall)) *)(A...)` correctly;
//  - clang 14 does NOT mangle regparm or thiscall (it does mangle fastcall
//    and stdcall): `f<int(*)(int)>` and `f<int(__attribute__((regparm(3)))
//    *)(int)>` get the same symbol, a compile error in one translation unit
//    and a silent COMDAT merge across two. Every template whose code depends
//    on the convention therefore also takes the convention as a non-type
//    template argument (CallConv), which is mangled.
// The attribute spelling exists once, in MOCKITNOW_FOR_EACH_CALLCONV_; the
// default convention has no attribute. The conventions are a property of
// the C++ type system on the target, which is why they are chosen here by
// the compiler's target macros and not by a platform/ source: every
// translation unit that names a mocked function's type must agree on them.
// Users must not use this header directly.
#ifndef MOCKITNOW_INTERNAL_FN_TRAITS_H_
#define MOCKITNOW_INTERNAL_FN_TRAITS_H_

#include <cstddef>
#include <string>
#include <type_traits>
#include <typeinfo>

#include "MockItNow/internal/core.h"
#include "MockItNow/internal/printer.h"

namespace MockItNow {
namespace internal {

enum class CallConv {
  kDefault,   // the platform's default (cdecl on i386, the only one on x86-64)
  kRegparm1,  // __attribute__((regparm(1))): eax
  kRegparm2,  // __attribute__((regparm(2))): eax, edx
  kRegparm3,  // __attribute__((regparm(3))): eax, edx, ecx
  kFastcall,  // __attribute__((fastcall)): ecx, edx; callee pops the rest
  kStdcall,   // __attribute__((stdcall)): callee pops
  kThiscall,  // __attribute__((thiscall)): ecx = first argument; callee pops
  kVectorcall,  // __attribute__((vectorcall)), Windows x64 (clang): vectors in xmm0-5
};

// X(NAME, ATTR) for every non-default convention of the target: of free
// functions (MOCKITNOW_FOR_EACH_CALLCONV_) and of member functions
// (..._MEMBER_CALLCONV_), and MOCKITNOW_MEMBER_CONV_, what a member without
// an attribute uses. i386 System V passes `this` like any first argument.
// Win32 (mingw gcc, as MSVC) calls members thiscall, and there a member
// pointer type spelled thiscall (or cdecl: gcc 12 then calls it thiscall
// all the same) is the plain one, so only the other attributes make new
// member types. x86-64 has one: __vectorcall, on Windows with clang (gcc
// has no such convention); the others it ignores, with a warning.
#if defined(__i386__)
#define MOCKITNOW_I386_CALLCONV_(X)               \
  X(kRegparm1, __attribute__((regparm(1))))       \
  X(kRegparm2, __attribute__((regparm(2))))       \
  X(kRegparm3, __attribute__((regparm(3))))       \
  X(kFastcall, __attribute__((fastcall)))         \
  X(kStdcall, __attribute__((stdcall)))
#define MOCKITNOW_FOR_EACH_CALLCONV_(X) \
  MOCKITNOW_I386_CALLCONV_(X) X(kThiscall, __attribute__((thiscall)))
#if defined(_WIN32)
#define MOCKITNOW_FOR_EACH_MEMBER_CALLCONV_(X) MOCKITNOW_I386_CALLCONV_(X)
#define MOCKITNOW_MEMBER_CONV_ kThiscall
#else
#define MOCKITNOW_FOR_EACH_MEMBER_CALLCONV_(X) MOCKITNOW_FOR_EACH_CALLCONV_(X)
#define MOCKITNOW_MEMBER_CONV_ kDefault
#endif
#elif defined(__x86_64__) && defined(_WIN32) && defined(__clang__)
#define MOCKITNOW_FOR_EACH_CALLCONV_(X) X(kVectorcall, __attribute__((vectorcall)))
#define MOCKITNOW_FOR_EACH_MEMBER_CALLCONV_(X) MOCKITNOW_FOR_EACH_CALLCONV_(X)
#define MOCKITNOW_MEMBER_CONV_ kDefault
#else
#define MOCKITNOW_FOR_EACH_CALLCONV_(X)
#define MOCKITNOW_FOR_EACH_MEMBER_CALLCONV_(X)
#define MOCKITNOW_MEMBER_CONV_ kDefault
#endif

// ConvFn<C, R, P...>::type: pointer to R(P...) called with convention C
// (what call-through calls the body through).
template <CallConv C, class R, class... P>
struct ConvFn;

// ConvEntry<C, Core, R, P...>::Call: the entry point the thunk jumps to, with
// convention C; a CRTP base of the trampoline `Core`, which provides
// `TakeCurrent()` and `Handle(reg, pin, entry, P&...)`. By reference: no
// argument is copied on the way in.
template <CallConv C, class Core, class R, class... P>
struct ConvEntry;

// The thunk jumps to Call with the stack the mocked function was called
// with, and gcc may call a function that binds locally (same file, no
// policy flags: KEEP_INLINING) on a stack it knows that function does not
// need aligned. Call realigns, so that the mock's code may use aligned SSE
// stores whatever its caller assumed.
#if defined(__i386__) || defined(__x86_64__)
#define MOCKITNOW_ENTRY_ALIGN_ __attribute__((force_align_arg_pointer))
#else
#define MOCKITNOW_ENTRY_ALIGN_
#endif

#define MOCKITNOW_CALLCONV_DEFS_(NAME, ATTR)                                 \
  template <class R, class... P>                                             \
  struct ConvFn<CallConv::NAME, R, P...> {                                   \
    using type = R(ATTR*)(P...);                                             \
  };                                                                         \
  template <class Core, class R, class... P>                                 \
  struct ConvEntry<CallConv::NAME, Core, R, P...> {                          \
    static R ATTR MOCKITNOW_ENTRY_ALIGN_ Call(P... p) {                      \
      const auto h = Core::TakeCurrent();                                    \
      return Core::Handle(h.reg, h.pin, h.entry, p...);                      \
    }                                                                        \
  };
MOCKITNOW_CALLCONV_DEFS_(kDefault, )
MOCKITNOW_FOR_EACH_CALLCONV_(MOCKITNOW_CALLCONV_DEFS_)
#undef MOCKITNOW_CALLCONV_DEFS_

template <CallConv C, bool IsMember, class R, class... P>
struct Trampoline;  // trampoline.h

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
    using TrampolineT = Trampoline<CallConv::CONV, false, R, A...>;                    \
    static constexpr std::size_t kArity = sizeof...(A);                      \
  };
#define MOCKITNOW_FREE_TRAITS_ALL_(CONV, ATTR)                               \
  MOCKITNOW_FREE_TRAITS_(CONV, ATTR, , false)                                \
  MOCKITNOW_FREE_TRAITS_(CONV, ATTR, noexcept, true)
MOCKITNOW_FREE_TRAITS_ALL_(kDefault, )
MOCKITNOW_FOR_EACH_CALLCONV_(MOCKITNOW_FREE_TRAITS_ALL_)
#undef MOCKITNOW_FREE_TRAITS_ALL_
#undef MOCKITNOW_FREE_TRAITS_

// Variadic functions match no specialisation: kSupported is false for them
// (Unmockable says why in words).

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
    using TrampolineT = Trampoline<CallConv::CONV, true, R, CONSTNESS C*, A...>;       \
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
MOCKITNOW_MEMBER_TRAITS_ALL_(MOCKITNOW_MEMBER_CONV_, )
MOCKITNOW_FOR_EACH_MEMBER_CALLCONV_(MOCKITNOW_MEMBER_TRAITS_ALL_)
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
// Whether a parameter of type T can arrive in a vector register (x86-64:
// floating point, GCC vector types, and any aggregate small enough to be
// passed in registers, since it may hold floats). Only integers, pointers,
// enums, references and classes passed by invisible reference surely
// cannot: for such signatures the fast redirect's entry leaves the vector
// registers alone (a dead register at a call costs nothing to lose).
template <class T>
constexpr bool MayUseVectorRegister() {
  using U = std::remove_cv_t<T>;
  // (references first and alone: sizeof would need the referred type complete)
  if constexpr (std::is_reference_v<T>) {
    return false;
  } else if constexpr (std::is_pointer_v<U> || std::is_enum_v<U> ||
                       std::is_member_pointer_v<U> || std::is_null_pointer_v<U> ||
                       (std::is_integral_v<U> && sizeof(U) <= 8)) {
    return false;
  } else if constexpr (std::is_class_v<U> || std::is_union_v<U>) {
    // Itanium C++ ABI: a class non-trivial for the purposes of calls is
    // passed by address (as Trampoline::SpecOf); one of more than 64 bytes
    // is passed in memory.
    constexpr bool by_address =
        !std::is_trivially_destructible_v<U> ||
        !(std::is_trivially_copy_constructible_v<U> ||
          std::is_trivially_move_constructible_v<U>);
    return !by_address && sizeof(U) <= 64;
  } else {
    return true;  // floating point, vector, complex, 128-bit integers: maybe
  }
}
template <class R, class... A>
constexpr bool MayUseVectorRegisters(R (*)(A...)) {
  return (false || ... || MayUseVectorRegister<A>());
}

template <class R, class... A>
constexpr std::size_t MaxVectorBytes(R (*)(A...)) {
  std::size_t m = VectorBytes<R>();
  ((m = VectorBytes<A>() > m ? VectorBytes<A>() : m), ...);
  return m;
}

}  // namespace internal
}  // namespace MockItNow

#endif  // MOCKITNOW_INTERNAL_FN_TRAITS_H_
