// Argument matchers of the direct API: MockItNow::Any and MockItNow::Matches.
//
// A recorded call matches each argument by value; the direct API
// (MOCKITNOW_EXPECT_CALL(fn).With(...), MatchArg) also takes these, and a
// Google Mock matcher through MockItNow/gmock.h.
#ifndef MOCKITNOW_MATCHERS_H_
#define MOCKITNOW_MATCHERS_H_

#include <string>
#include <utility>

namespace MockItNow {

// Matches any value of an argument (direct API: .With(MockItNow::Any, 3)).
struct AnyArg {};
inline constexpr AnyArg Any{};

// Matches an argument with a predicate (direct API).
//
//   MOCKITNOW_EXPECT_CALL(Parse).With(MockItNow::Matches(
//       [](const std::string& s) { return !s.empty(); }, "non-empty"));
template <class F>
struct PredicateArg {
  F fn;
  std::string description;
};
template <class F>
PredicateArg<F> Matches(F fn, std::string description = "<predicate>") {
  return {std::move(fn), std::move(description)};
}

}  // namespace MockItNow

#endif  // MOCKITNOW_MATCHERS_H_
