// What registration needs to know about a mocked function, made from its
// type: the SignatureInfo the registry checks and the thunk's target, and the
// address of the code a function or member pointer names.
// Users must not use this header directly.
#ifndef MOCKITNOW_INTERNAL_SIGNATURE_H_
#define MOCKITNOW_INTERNAL_SIGNATURE_H_

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <typeinfo>

#include "MockItNow/internal/backend.h"
#include "MockItNow/internal/core.h"
#include "MockItNow/internal/fn_traits.h"
#include "MockItNow/internal/trampoline.h"

namespace MockItNow {
namespace internal {

// CC is only there to be mangled: clang 14 gives regparm/thiscall and
// default-convention instantiations the same symbol (see fn_traits.h).
template <class F, CallConv CC = FnTraits<F>::kConv>
SignatureInfo MakeSignatureInfo() {
  using Tr = FnTraits<F>;
  SignatureInfo info;
  info.signature = &typeid(F);
  info.target = reinterpret_cast<void*>(&Tr::TrampolineT::Call);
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
  info.vector_args =
      MayUseVectorRegisters(static_cast<typename Tr::UserSig*>(nullptr));
  info.register_args = (Tr::kArity > 0 || Tr::kMember) &&
                       (CC == CallConv::kRegparm1 || CC == CallConv::kRegparm2 ||
                        CC == CallConv::kRegparm3 || CC == CallConv::kFastcall ||
                        CC == CallConv::kThiscall);
  info.arg_specs = Tr::TrampolineT::kSpecs;
  info.arg_count = Tr::kArity + (Tr::kMember ? 1 : 0);
  info.backend_ends = EndsOf(static_cast<typename Tr::TrampolineT*>(nullptr));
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

#endif  // MOCKITNOW_INTERNAL_SIGNATURE_H_
