// libFuzzer target (issue #13): fuzzed argument values of many types go
// through recording, matching, conversion of returned values and message
// printing. It traps when an invariant breaks; ASan/UBSan catch the rest.
//   - A call with the expected arguments (equal values in other buffers) is
//     matched and returns the recorded value; one with other arguments is
//     reported, never matched silently.
//   - A returned value of another arithmetic type is taken exactly when it
//     keeps its value (internal::KeepsValue), else it is a usage error.
//   - Every message is at most Session::kMaxMessageBytes and holds only
//     printable ASCII, newlines and well-formed UTF-8 (bytes are escaped).
// ctest runs it for 60 s on the ASan leg (`fuzz.match_and_print`).
#define MOCKITNOW_NO_GTEST
#include <MockItNow/MockItNow.h>

#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "fuzz_cut.h"

namespace {

struct Collect : MockItNow::Reporter {
  std::vector<MockItNow::Failure> seen;
  void ReportFailure(const MockItNow::Failure& f) override { seen.push_back(f); }
  std::size_t Count(MockItNow::Failure::Kind k) const {
    std::size_t n = 0;
    for (const auto& f : seen) n += f.kind == k;
    return n;
  }
};

[[noreturn]] void Broken(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz invariant broken: %s\n%.2000s\n", what, detail.c_str());
  __builtin_trap();
}

// Printable ASCII, '\n', or a well-formed UTF-8 sequence (no overlongs, no
// surrogates, at most U+10FFFF).
bool Clean(const std::string& s) {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const auto* end = p + s.size();
  while (p < end) {
    const unsigned c = *p;
    if (c == '\n' || (c >= 0x20 && c < 0x7f)) {
      ++p;
      continue;
    }
    int n = c >= 0xc2 && c <= 0xdf ? 1 : c >= 0xe0 && c <= 0xef ? 2 : c >= 0xf0 && c <= 0xf4 ? 3 : -1;
    if (n < 0 || end - p <= n) return false;
    unsigned cp = c & (0x3f >> n);
    for (int i = 1; i <= n; ++i) {
      if ((p[i] & 0xc0) != 0x80) return false;
      cp = cp << 6 | (p[i] & 0x3f);
    }
    if ((n == 2 && (cp < 0x800 || (cp >= 0xd800 && cp <= 0xdfff))) ||
        (n == 3 && (cp < 0x10000 || cp > 0x10ffff)))
      return false;
    p += n + 1;
  }
  return true;
}

// One expectation and one call in a Mocker of their own, so that an earlier
// expectation left unmatched cannot answer this call.
template <class Expect, class Call>
void OneCall(Collect& c, bool same, int ret, Expect expect, Call call, const char* fn) {
  const std::size_t wrong0 = c.Count(MockItNow::Failure::Kind::kWrongArguments) +
                             c.Count(MockItNow::Failure::Kind::kUnexpectedCall);
  int got = 0;
  {
    MockItNow::Mocker mocker;
    expect(mocker);
    got = call();
  }
  const std::size_t wrong = c.Count(MockItNow::Failure::Kind::kWrongArguments) +
                            c.Count(MockItNow::Failure::Kind::kUnexpectedCall) - wrong0;
  if (same && (got != ret || wrong != 0))
    Broken(fn, "a call with the expected arguments was not matched");
  if (!same && wrong == 0 && got == ret)
    return;  // the fuzzed "other" arguments happened to be equal
  if (!same && wrong == 0) Broken(fn, "a call with other arguments was not reported");
}

template <class V>
void ReturnOfAnotherType(Collect& c, V v) {
  const std::size_t usage0 = c.Count(MockItNow::Failure::Kind::kUsage);
  const bool keeps = MockItNow::internal::KeepsValue<int>(v);
  int got = 0;
  {
    MockItNow::Mocker mocker;
    REGISTER(Fz::Num);
    RECORD {
      Fz::Num(1, 2.0, 'c', 4);
      MOCKITNOW_LAST_CALL().Return(v);  // the erased path (std::any)
    }
    REPLAY { got = Fz::Num(1, 2.0, 'c', 4); }
  }
  {
    MockItNow::Mocker mocker;
    MOCKITNOW_EXPECT_CALL(Fz::Num).Return(v);  // the typed path
    (void)Fz::Num(1, 2.0, 'c', 4);
  }
  const std::size_t usage = c.Count(MockItNow::Failure::Kind::kUsage) - usage0;
  if (keeps && (usage != 0 || got != static_cast<int>(v)))
    Broken("Return", "a value that an int holds unchanged was refused or changed");
  if (!keeps && usage != 2) Broken("Return", "a value changed by the conversion was taken");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  Collect c;
  MockItNow::Reporter* previous = MockItNow::SetReporter(&c);
  const int rounds = in.ConsumeIntegralInRange(1, 4);
  for (int k = 0; k < rounds && in.remaining_bytes() > 0; ++k) {
    const bool same = in.ConsumeBool();
    const int ret = in.ConsumeIntegral<int>();
    switch (in.ConsumeIntegralInRange(0, 5)) {
      case 0: {
        const int i = in.ConsumeIntegral<int>();
        const double d = in.ConsumeFloatingPoint<double>();  // NaN, inf, subnormal
        const char ch = in.ConsumeIntegral<char>();
        const auto u = in.ConsumeIntegral<unsigned long long>();
        const int i2 = same ? i : in.ConsumeIntegral<int>();
        const double d2 = same ? d : in.ConsumeFloatingPoint<double>();
        OneCall(c, same, ret,
                [&](MockItNow::Mocker&) {
                  MOCKITNOW_EXPECT_CALL(Fz::Num).With(i, d, ch, u).Return(ret);
                },
                [&] { return Fz::Num(i2, d2, ch, u); }, "Num");
        break;
      }
      case 1: {
        const std::string s = in.ConsumeRandomLengthString(2000);
        const std::string cs = in.ConsumeRandomLengthString(600);
        const std::string sv = in.ConsumeRandomLengthString(600);  // may hold NULs
        // The call's arguments live in other buffers: C strings and views are
        // compared by content, and recorded as copies.
        const std::string s2 = same ? s : in.ConsumeRandomLengthString(2000);
        const std::string cs2 = same ? cs : in.ConsumeRandomLengthString(600);
        const std::string sv2 = same ? sv : in.ConsumeRandomLengthString(600);
        OneCall(c, same, ret,
                [&](MockItNow::Mocker& m) {
                  REGISTER(Fz::Text);
                  RECORD {
                    std::string tmp_cs = cs, tmp_sv = sv;  // gone before REPLAY
                    MOCKITNOW_EXPECT_RETURN(
                        Fz::Text(s, tmp_cs.c_str(), std::string_view(tmp_sv)), ret);
                  }
                  (void)m;
                },
                [&] {
                  int r = 0;
                  REPLAY { r = Fz::Text(s2, cs2.c_str(), std::string_view(sv2)); }
                  return r;
                },
                "Text");
        break;
      }
      case 2: {
        std::vector<int> v(in.ConsumeIntegralInRange<std::size_t>(0, 64));
        for (int& x : v) x = in.ConsumeIntegral<int>();
        const std::pair<int, std::string> p{in.ConsumeIntegral<int>(),
                                            in.ConsumeRandomLengthString(400)};
        double od = in.ConsumeFloatingPoint<double>();
        if (std::isnan(od)) od = 0;  // optional's == has NaN != NaN
        const std::optional<double> o =
            in.ConsumeBool() ? std::optional<double>(od) : std::nullopt;
        std::vector<int> v2 = v;
        if (!same && !v2.empty()) v2[in.ConsumeIntegralInRange<std::size_t>(0, v2.size() - 1)] ^= 1;
        if (!same && v2.empty()) v2.push_back(in.ConsumeIntegral<int>());
        OneCall(c, same, ret,
                [&](MockItNow::Mocker&) {
                  MOCKITNOW_EXPECT_CALL(Fz::Seq).With(v, p, o).Return(ret);
                },
                [&] { return Fz::Seq(v2, p, o); }, "Seq");
        break;
      }
      case 3: {
        Fz::Blob b{};
        const auto bytes = in.ConsumeBytes<unsigned char>(sizeof b.bytes);
        if (!bytes.empty()) std::memcpy(b.bytes, bytes.data(), bytes.size());
        const float f = in.ConsumeFloatingPoint<float>();
        Fz::Blob b2 = b;
        if (!same) b2.bytes[in.ConsumeIntegralInRange<std::size_t>(0, sizeof b.bytes - 1)] ^= 1;
        OneCall(c, same, ret,
                [&](MockItNow::Mocker&) {
                  MOCKITNOW_EXPECT_CALL(Fz::Raw).With(b, f).Return(ret);
                },
                [&] { return Fz::Raw(b2, f); }, "Raw");
        break;
      }
      case 4:
        switch (in.ConsumeIntegralInRange(0, 3)) {
          case 0: ReturnOfAnotherType(c, in.ConsumeIntegral<long long>()); break;
          case 1: ReturnOfAnotherType(c, in.ConsumeIntegral<unsigned>()); break;
          case 2: ReturnOfAnotherType(c, in.ConsumeFloatingPoint<double>()); break;
          default: ReturnOfAnotherType(c, in.ConsumeFloatingPoint<float>()); break;
        }
        break;
      default: {
        // An unexpected call: nothing recorded for it.
        const std::string s = in.ConsumeRandomLengthString(3000);
        MockItNow::Mocker mocker;
        REGISTER(Fz::Text);
        (void)Fz::Text(s, s.c_str(), std::string_view(s));
        break;
      }
    }
  }
  MockItNow::SetReporter(previous);
  for (const auto& f : c.seen) {
    if (f.message.size() > MockItNow::internal::Session::kMaxMessageBytes)
      Broken("message size", f.message.substr(0, 500));
    if (!Clean(f.message)) Broken("message bytes", f.message);
  }
  return 0;
}
