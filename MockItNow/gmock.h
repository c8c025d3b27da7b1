// MockItNow with Google Mock's matchers: testing::Gt(3), testing::HasSubstr,
// testing::Pointee, testing::_ and every other gMock matcher are taken
// wherever MockItNow matches an argument.
//
//   #include <MockItNow/gmock.h>
//   MOCKITNOW_EXPECT_CALL(Config::Load)
//       .With(testing::HasSubstr(".cfg"), testing::Gt(0))
//       .Return(true);
//   MOCKITNOW_EXPECT_CALL(Store::Put).MatchArg(1, testing::Pointee(7));
//   RECORD { EXPECT_RETURN(Parse(MockItNow::That(testing::StartsWith("/etc"))), 0); }
//
// A mismatch prints the matcher's own description and gMock's explanation
// ("argument 0 is 2, expected a value that is > 3"). This header includes
// <MockItNow/gtest.h>, so failures are Google Test failures and values print
// with Google Test's printer. Without it nothing of gMock is needed; when
// <gmock/gmock.h> is included before <MockItNow/gtest.h>, the latter
// includes this header itself.
#ifndef MOCKITNOW_GMOCK_H_
#define MOCKITNOW_GMOCK_H_

#include <gmock/gmock.h>

#include <functional>
#include <sstream>
#include <string>
#include <type_traits>

#include "MockItNow/gtest.h"

namespace MockItNow {
namespace internal {

// A gMock matcher for an argument of type D: anything that converts to
// testing::Matcher<const D&> and is not itself a value of type D (a value
// stays a value, compared with MockItNow's equality rules).
// testing::Matcher<T> names its argument type, so LAST_CALL().MatchArg()
// can take it without knowing the mocked signature.
template <class T>
struct ForeignTypedMatcher<::testing::Matcher<T>> {
  using type = T;
};

template <class M>
struct IsTypedGMockMatcher : std::false_type {};
template <class T>
struct IsTypedGMockMatcher<::testing::Matcher<T>> : std::true_type {};

template <class M, class D>
constexpr bool IsGMockMatcherFor() {
  if constexpr (!std::is_class_v<M> || !IsComplete<D>::value) {
    return false;
  } else if constexpr (IsTypedGMockMatcher<M>::value) {
    // testing::Matcher<T>: taken where the argument converts to T.
    return std::is_convertible_v<const D&, typename ForeignTypedMatcher<M>::type>;
  } else {
    return !std::is_convertible_v<const M&, D> &&
           std::is_convertible_v<const M&, ::testing::Matcher<const D&>>;
  }
}

template <class M, class D>
struct ForeignMatcher<M, D, std::enable_if_t<IsGMockMatcherFor<M, D>()>>
    : std::true_type {
  static std::function<bool(const D&, std::string*)> Bind(const M& m,
                                                           std::string* description) {
    ::testing::Matcher<const D&> matcher = ::testing::MatcherCast<const D&>(m);
    std::ostringstream os;
    matcher.DescribeTo(&os);
    *description = os.str();
    return [matcher](const D& v, std::string* explanation) {
      ::testing::StringMatchResultListener listener;
      const bool ok = matcher.MatchAndExplain(v, &listener);
      if (explanation) *explanation = listener.str();
      return ok;
    };
  }
};

}  // namespace internal
}  // namespace MockItNow

#endif  // MOCKITNOW_GMOCK_H_
