// Shared helpers of the hardcases tests: deterministic bit patterns, bitwise
// comparison, CPU detection and a reporter that counts instead of failing.
//
// Nothing here uses Google Test, so that the AVX / AVX-512 drivers (compiled
// with -mavx / -mavx512f and called only after a run-time CPU check) can
// include it without pulling Google Test's inline code into those TUs.
#ifndef MOCKITNOW_TESTS_HARDCASES_HC_SUPPORT_H_
#define MOCKITNOW_TESTS_HARDCASES_HC_SUPPORT_H_

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <MockItNow/Reporter.h>

namespace hc {

// Patterns per type. The issue asks for >= 100 000 on every leg; the loops
// are cheap enough for that. MOCKITNOW_HARDCASES_PATTERNS overrides the count
// (documented in tests/hardcases/README.md as the emulator knob; never needed
// on native legs).
inline std::size_t PatternCount() {
  if (const char* s = std::getenv("MOCKITNOW_HARDCASES_PATTERNS")) {
    long v = std::strtol(s, nullptr, 10);
    if (v > 0) return static_cast<std::size_t>(v);
  }
  return 100000;
}

// splitmix64: deterministic, fast, good enough for bit patterns.
struct Rng {
  std::uint64_t s;
  explicit Rng(std::uint64_t seed) : s(seed) {}
  std::uint64_t Next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  void Fill(void* p, std::size_t n) {
    auto* b = static_cast<unsigned char*>(p);
    while (n) {
      std::uint64_t v = Next();
      std::size_t k = n < 8 ? n : 8;
      std::memcpy(b, &v, k);
      b += k;
      n -= k;
    }
  }
};

// Bytes of a value that carry information (long double: 10 of 12/16).
template <class T>
constexpr std::size_t SignificantBytes() {
  return sizeof(T);
}
template <>
constexpr std::size_t SignificantBytes<long double>() {
  return sizeof(long double) > 10 ? 10 : sizeof(long double);
}

template <class T>
bool SameBits(const T& a, const T& b) {
  return std::memcmp(&a, &b, SignificantBytes<T>()) == 0;
}

template <class T>
std::string Hex(const T& v) {
  std::string s = "0x";
  const auto* b = reinterpret_cast<const unsigned char*>(&v);
  char buf[4];
  for (std::size_t i = SignificantBytes<T>(); i-- > 0;) {
    std::snprintf(buf, sizeof buf, "%02x", b[i]);
    s += buf;
  }
  return s;
}

// Counts MockItNow failures (the 100 000-pattern loops must not turn one bug
// into 100 000 Google Test failures) and keeps the first few messages.
class CountingReporter : public MockItNow::Reporter {
 public:
  CountingReporter() : previous_(MockItNow::SetReporter(this)) {}
  ~CountingReporter() override { MockItNow::SetReporter(previous_); }
  void ReportFailure(const MockItNow::Failure& f) override {
    ++count;
    if (messages.size() < 3) messages.push_back(f.message);
  }
  unsigned long count = 0;
  std::vector<std::string> messages;

 private:
  MockItNow::Reporter* previous_;
};

// The outcome of one suite, in plain types (crosses -mavx TU boundaries).
struct Result {
  unsigned long checks = 0;
  unsigned long failures = 0;
  std::string first;  // the first few failures, for the test log
  void Check(bool ok, const std::string& what) {
    ++checks;
    if (ok) return;
    if (++failures <= 5) first += what + "\n";
  }
  void Merge(const CountingReporter& r, const char* where) {
    checks += 1;
    if (!r.count) return;
    failures += r.count;
    first += std::string(where) + ": " + std::to_string(r.count) +
             " MockItNow failure(s), first:\n";
    for (const auto& m : r.messages) first += m + "\n";
  }
};

inline bool CpuHas(const char* feature) {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_cpu_init();
  if (!std::strcmp(feature, "avx")) return __builtin_cpu_supports("avx");
  if (!std::strcmp(feature, "avx512f")) return __builtin_cpu_supports("avx512f");
#endif
  (void)feature;
  return false;
}

}  // namespace hc

#endif  // MOCKITNOW_TESTS_HARDCASES_HC_SUPPORT_H_
