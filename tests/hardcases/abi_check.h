// The four passes every corpus signature goes through:
//   1. the unmocked call: result r0 and digest d0 of what the body saw;
//   2. RECORD/REPLAY: the recorded arguments match the replayed call and the
//      recorded return value arrives;
//   3. EXPECT_CALL_THROUGH: the real body sees exactly d0 and returns r0;
//   4. direct API Invoke(): the mock sees the caller's arguments (same digest)
//      and its return value arrives.
#ifndef MOCKITNOW_TESTS_HARDCASES_ABI_CHECK_H_
#define MOCKITNOW_TESTS_HARDCASES_ABI_CHECK_H_

#include <tuple>
#include <type_traits>
#include <utility>

#include "cut/abi.h"
#include "test_support.h"

namespace hcabi_test {

using hcabi::Digest;
using hcabi::g_digest;

struct NoValue {};

template <class R>
bool Same(const R& a, const R& b) {
  if constexpr (std::is_void_v<R>) return true;
  else return a == b;
}

// Free functions.
template <class R, class... P, class Ret, class... A>
void CheckFree(const char* name, R (*fn)(P...), const Ret& mocked, A... args) {
  const std::tuple<A...> original(args...);
  // 1. unmocked
  using Stored = std::conditional_t<std::is_void_v<R>, NoValue, R>;
  std::tuple<A...> t = original;
  g_digest = 0;
  Stored r0{};
  if constexpr (std::is_void_v<R>) {
    std::apply(fn, t);
  } else {
    r0 = std::apply(fn, t);
  }
  const std::uint64_t d0 = g_digest;
  ASSERT_NE(d0, 0u) << name << ": the body did not run";
  t = original;
  ASSERT_EQ(d0, std::apply([](auto&... a) { return Digest(a...); }, t))
      << name << ": test and body disagree on the digest";
  // 2. RECORD / REPLAY
  {
    MockItNow::Mocker mocker;
    mocker.Register(fn, name);
    t = original;
    g_digest = 0;
    MOCKITNOW_RECORD {
      if constexpr (std::is_void_v<R>) {
        std::apply(fn, t);
      } else {
        MOCKITNOW_EXPECT_RETURN(std::apply(fn, t), static_cast<R>(mocked));
      }
    }
    EXPECT_EQ(g_digest, 0u) << name << ": a RECORD call ran the body";
    t = original;
    MOCKITNOW_REPLAY {
      if constexpr (std::is_void_v<R>) {
        std::apply(fn, t);
      } else {
        const R r = std::apply(fn, t);
        EXPECT_TRUE(Same<R>(r, static_cast<R>(mocked))) << name << ": mocked return lost";
      }
    }
    EXPECT_EQ(g_digest, 0u) << name << ": a replayed mock ran the body";
  }
  // 3. EXPECT_CALL_THROUGH
  {
    MockItNow::Mocker mocker;
    mocker.Register(fn, name);
    t = original;
    MOCKITNOW_RECORD { MOCKITNOW_EXPECT_CALL_THROUGH(std::apply(fn, t)); }
    t = original;
    g_digest = 0;
    MOCKITNOW_REPLAY {
      if constexpr (std::is_void_v<R>) {
        std::apply(fn, t);
      } else {
        const R r = std::apply(fn, t);
        EXPECT_TRUE(Same<R>(r, r0)) << name << ": call-through return differs";
      }
    }
    EXPECT_EQ(g_digest, d0) << name << ": the body saw other arguments in call-through";
  }
  // 4. Invoke
  {
    MockItNow::Mocker mocker;
    std::uint64_t seen = 0;
    mocker.Expect(fn, name).Invoke([&](auto&... a) -> R {
      seen = Digest(a...);
      if constexpr (!std::is_void_v<R>) return static_cast<R>(mocked);
    });
    t = original;
    g_digest = 0;
    if constexpr (std::is_void_v<R>) {
      std::apply(fn, t);
    } else {
      const R r = std::apply(fn, t);
      EXPECT_TRUE(Same<R>(r, static_cast<R>(mocked))) << name << ": Invoke return lost";
    }
    EXPECT_EQ(seen, d0) << name << ": the mock saw other arguments";
    EXPECT_EQ(g_digest, 0u) << name << ": the mocked body ran";
  }
}

// Member functions: `obj` is the object; the digest includes *this.
template <class F, class C, class Ret, class... A>
void CheckMember(const char* name, F pm, C& obj, const Ret& mocked, A... args) {
  using R = typename MockItNow::internal::FnTraits<F>::Ret;
  const std::tuple<A...> original(args...);
  auto call = [&](std::tuple<A...>& t) -> R {
    return std::apply([&](auto&... a) -> R { return (obj.*pm)(a...); }, t);
  };
  std::tuple<A...> t = original;
  g_digest = 0;
  const R r0 = call(t);
  const std::uint64_t d0 = g_digest;
  ASSERT_NE(d0, 0u);
  {
    MockItNow::Mocker mocker;
    mocker.Register(pm, name);
    t = original;
    MOCKITNOW_RECORD { MOCKITNOW_EXPECT_RETURN(call(t), static_cast<R>(mocked)); }
    t = original;
    g_digest = 0;
    MOCKITNOW_REPLAY {
      EXPECT_TRUE(Same<R>(call(t), static_cast<R>(mocked))) << name << ": mocked return lost";
    }
    EXPECT_EQ(g_digest, 0u);
  }
  {
    MockItNow::Mocker mocker;
    mocker.Register(pm, name);
    t = original;
    MOCKITNOW_RECORD { MOCKITNOW_EXPECT_CALL_THROUGH(call(t)); }
    t = original;
    g_digest = 0;
    MOCKITNOW_REPLAY { EXPECT_TRUE(Same<R>(call(t), r0)) << name << ": call-through return"; }
    EXPECT_EQ(g_digest, d0) << name << ": the body saw other arguments in call-through";
  }
  {
    MockItNow::Mocker mocker;
    std::uint64_t seen = 0;
    const void* self = nullptr;
    mocker.Expect(pm, name).Invoke([&](auto& me, auto&... a) -> R {
      self = me;
      seen = Digest(*me, a...);
      return static_cast<R>(mocked);
    });
    t = original;
    EXPECT_TRUE(Same<R>(call(t), static_cast<R>(mocked))) << name << ": Invoke return lost";
    EXPECT_EQ(seen, d0) << name << ": the mock saw other arguments";
    EXPECT_EQ(self, static_cast<const void*>(&obj)) << name << ": `this` differs";
  }
}

}  // namespace hcabi_test

#define HC_FREE(fn, mocked, ...) \
  ::hcabi_test::CheckFree(#fn, &::hcabi::fn, mocked, __VA_ARGS__)
#define HC_MEMBER(fn, obj, mocked, ...) \
  ::hcabi_test::CheckMember(#fn, &::hcabi::fn, obj, mocked, __VA_ARGS__)

#endif  // MOCKITNOW_TESTS_HARDCASES_ABI_CHECK_H_
