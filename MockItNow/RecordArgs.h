// What a RECORD call can be given in place of an argument:
// MockItNow::Out(value), an out-parameter that REPLAY fills in, and
// MockItNow::That(matcher), an argument matched rather than compared.
#ifndef MOCKITNOW_RECORDARGS_H_
#define MOCKITNOW_RECORDARGS_H_

#include <any>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "MockItNow/internal/core.h"
#include "MockItNow/internal/typed.h"

namespace MockItNow {

namespace internal {

// MockItNow::Out(value): see Out() below.
template <class U>
class OutSlot : public OutSlotBase {
 public:
  explicit OutSlot(U v) : value_(std::move(v)) {}
  const void* address() const override { return &value_; }
  const std::type_info& type() const override { return typeid(U); }
  std::any value() const override { return std::any(value_); }
  U* get() { return &value_; }

 private:
  U value_;
};

template <class U>
using IsOpaque = std::conjunction<std::disjunction<std::is_class<U>, std::is_union<U>>,
                                  std::negation<IsComplete<U>>>;

template <class T>
class OutArg {
 public:
  explicit OutArg(T v) : value_(std::move(v)) {}
  // An incomplete class U is let through so that Make() can say why it fails.
  template <class U, class = std::enable_if_t<std::disjunction_v<
                         IsOpaque<U>, std::is_constructible<U, const T&>>>>
  operator U*() const {
    return Make<U>();
  }
  template <class U, class = std::enable_if_t<std::disjunction_v<
                         IsOpaque<U>, std::is_constructible<U, const T&>>>>
  operator U&() const {
    return *Make<U>();
  }

 private:
  template <class U>
  U* Make() const {
    static_assert(IsComplete<U>::value,
                  "MockItNow: Out() cannot write a value through a pointer or reference "
                  "to an incomplete type (an opaque handle); a T** parameter can "
                  "receive a T*: Out(handle)");
    if constexpr (IsComplete<U>::value) {
      Session& s = RequireSession("MockItNow::Out()", __FILE__, __LINE__);
      const std::string loss =
          LossOf<std::remove_cv_t<U>>(value_, "what the parameter receives");
      if (!loss.empty())
        s.ReportUsage("MockItNow: MockItNow::Out(): " + loss, s.phase_loc().file.c_str(),
                      s.phase_loc().line);
      auto slot = std::make_unique<OutSlot<U>>(U(value_));
      U* p = slot->get();
      s.AddOutSlot(std::move(slot));
      return p;
    } else {
      return nullptr;
    }
  }
  T value_;
};

// MockItNow::That(matcher): see That() below. The slot holds the object a
// RECORD argument is converted from; its value is a sentinel where the type
// has one, so that a by-value copy of it is still recognised.
inline unsigned NextThatSerial() {
  static std::atomic<unsigned> serial{0};
  return ++serial;
}
template <class U>
constexpr bool kThatSentinel =
    (std::is_integral_v<U> && !std::is_same_v<U, bool> && sizeof(U) >= 4) ||
    (std::is_enum_v<U> && sizeof(U) >= 4) || std::is_same_v<U, float> ||
    std::is_same_v<U, double> ||
    (std::is_pointer_v<U> && !std::is_function_v<std::remove_pointer_t<U>>) ||
    std::is_same_v<U, std::string>;

template <class U>
class ThatSlot : public OutSlotBase {
 public:
  using Fn = std::function<bool(const U&, std::string*)>;
  ThatSlot(Fn fn, std::string description, bool foreign)
      : fn_(std::move(fn)), description_(std::move(description)), foreign_(foreign) {
    const unsigned serial = NextThatSerial();
    if constexpr (std::is_pointer_v<U> && kThatSentinel<U>) {
      // A pointer to zeroed memory of its own: unique, and harmless if an
      // unregistered function reads through it.
      using P = std::remove_cv_t<std::remove_pointer_t<U>>;
      std::size_t bytes = 16;
      if constexpr (IsComplete<P>::value && !std::is_void_v<P>) bytes += sizeof(P);
      buffer_.resize(bytes / sizeof(std::max_align_t) + 1);  // value-initialised: zero
      value_ = reinterpret_cast<U>(const_cast<unsigned char*>(
          reinterpret_cast<const unsigned char*>(buffer_.data())));
    } else if constexpr (std::is_same_v<U, std::string>) {
      value_ = "\x01MockItNow::That#" + std::to_string(serial);
    } else if constexpr (std::is_floating_point_v<U>) {
      // A quiet NaN whose payload is the serial.
      value_ = std::numeric_limits<U>::quiet_NaN();
      unsigned char b[sizeof(U)];
      std::memcpy(b, &value_, sizeof(U));
      b[0] = static_cast<unsigned char>(serial);
      b[1] = static_cast<unsigned char>(serial >> 8);
      std::memcpy(&value_, b, sizeof(U));
    } else if constexpr (kThatSentinel<U>) {
      // An integer no test writes by accident: a fixed pattern and the serial.
      std::uint64_t bits = 0x7A11C0DE5EED0000ull ^ (std::uint64_t{serial} * 0x9E3779B1u);
      std::memcpy(&value_, &bits, sizeof(U));
    }
  }
  const void* address() const override { return &value_; }
  const std::type_info& type() const override { return typeid(U); }
  std::any value() const override { return {}; }
  bool IsThat() const override { return true; }
  bool Identifies(const void* arg, bool* weak) const override {
    *weak = !kThatSentinel<U>;
    if constexpr (std::is_same_v<U, std::string>)
      return *static_cast<const std::string*>(arg) == value_;
    else if constexpr (kThatSentinel<U>)
      return std::memcmp(arg, &value_, sizeof(U)) == 0;
    else
      return true;
  }
  const void* Matcher() const override { return &fn_; }
  const std::string& Description() const override { return description_; }
  bool Foreign() const override { return foreign_; }
  U* get() { return &value_; }

 private:
  U value_{};
  std::vector<std::max_align_t> buffer_;
  Fn fn_;
  std::string description_;
  bool foreign_;
};

template <class M>
class ThatArg {
 public:
  explicit ThatArg(M m) : m_(std::move(m)) {}
  // A by-value or const-reference parameter of type U (an rvalue reference
  // cannot bind to it).
  template <class U>
  operator U&() const {
    return *Make<std::remove_cv_t<U>>();
  }

 private:
  template <class U>
  U* Make() const {
    static_assert(IsComplete<U>::value && std::is_default_constructible_v<U>,
                  "MockItNow::That() stands for an argument whose type is complete and "
                  "default-constructible; match other arguments with "
                  "MOCKITNOW_EXPECT_CALL(...).With(...)");
    if constexpr (IsComplete<U>::value && std::is_default_constructible_v<U>) {
      static_assert(kBindable<M, U>,
                    "MockItNow::That() takes MockItNow::Any, MockItNow::Matches(fn), "
                    "a predicate on the argument's type, or a Google Mock matcher "
                    "(include <MockItNow/gmock.h>)");
      BoundMatcher<U> b;
      if constexpr (kBindable<M, U>) b = BindMatcher<U>(m_);
      Session& s = RequireSession("MockItNow::That()", __FILE__, __LINE__);
      if (s.phase() != Phase::kRecord)
        throw UsageError(
            "MockItNow: MockItNow::That() outside RECORD: it stands for an argument "
            "of a recorded call; outside RECORD match arguments with "
            "MOCKITNOW_EXPECT_CALL(...).With(...)");
      auto slot = std::make_unique<ThatSlot<U>>(std::move(b.fn), std::move(b.description),
                                                b.foreign);
      U* p = slot->get();
      s.AddOutSlot(std::move(slot));
      return p;
    } else {
      return nullptr;
    }
  }
  M m_;
};

}  // namespace internal

// In a RECORD call, stands for an argument that is matched rather than
// compared: a Google Mock matcher (with <MockItNow/gmock.h>), a predicate on
// the argument's type, MockItNow::Matches(fn, "description") or
// MockItNow::Any. A reference parameter is recognised by address, a
// by-value one by a sentinel value (integers of 4 bytes or more, float,
// double, pointers, std::string); a bool, a small integer or a class taken
// by value only when no other parameter of the call has its type.
//
//   RECORD { EXPECT_RETURN(Load(MockItNow::That(testing::EndsWith(".cfg"))), true); }
template <class M>
internal::ThatArg<internal::Decay<M>> That(M&& matcher) {
  return internal::ThatArg<internal::Decay<M>>(std::forward<M>(matcher));
}

// In a RECORD call, stands for an out-parameter that REPLAY fills in.
//
//   RECORD { EXPECT_RETURN(screen.GetSize(MockItNow::Out(640), MockItNow::Out(480)), true); }
template <class T>
internal::OutArg<internal::Decay<T>> Out(T&& value) {
  return internal::OutArg<internal::Decay<T>>(std::forward<T>(value));
}

}  // namespace MockItNow

#endif  // MOCKITNOW_RECORDARGS_H_
