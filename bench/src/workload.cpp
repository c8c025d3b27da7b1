// An abstraction-heavy workload in the style of Stepanov's abstraction
// penalty benchmark: the same sum computed through growing layers of
// iterator and function-object abstraction (a value wrapper, a pointer-like
// iterator class, reverse iterators of reverse iterators, a plus functor and
// a generic accumulate). At -O2 the layers inline away, so the copy compiled
// with -pg -mfentry or -fpatchable-function-entry pays only at the entry of
// the few functions that stay out of line, while -finstrument-functions
// puts two hook calls around every inlined layer (the peer figure is 29-40x).
#include <cstddef>

#include "bench.h"

#define BENCH_CAT2(a, b) a##_##b
#define BENCH_CAT(a, b) BENCH_CAT2(a, b)

namespace {

struct Double {
  double value;
  Double() : value(0) {}
  Double(double v) : value(v) {}  // NOLINT: implicit like Stepanov's
  Double operator+(const Double& o) const { return Double(value + o.value); }
};

template <class T>
struct Plus {
  T operator()(const T& a, const T& b) const { return a + b; }
};

template <class T>
class Pointer {  // a pointer wrapped in an iterator class
 public:
  using value_type = T;
  Pointer() : p_(nullptr) {}
  explicit Pointer(T* p) : p_(p) {}
  T& operator*() const { return *p_; }
  Pointer& operator++() {
    ++p_;
    return *this;
  }
  Pointer& operator--() {
    --p_;
    return *this;
  }
  bool operator!=(const Pointer& o) const { return p_ != o.p_; }

 private:
  T* p_;
};

template <class It>
class Reverse {  // std::reverse_iterator, rewritten to keep it in this TU
 public:
  using value_type = typename It::value_type;
  Reverse() = default;
  explicit Reverse(It it) : it_(it) {}
  value_type& operator*() const {
    It tmp = it_;
    --tmp;
    return *tmp;
  }
  Reverse& operator++() {
    --it_;
    return *this;
  }
  Reverse& operator--() {
    ++it_;
    return *this;
  }
  bool operator!=(const Reverse& o) const { return it_ != o.it_; }

 private:
  It it_;
};

template <class It, class T, class Op>
T Accumulate(It first, It last, T init, Op op) {
  for (; first != last; ++first) init = op(init, *first);
  return init;
}

template <class T>
struct RawIt {  // lets Reverse wrap a raw pointer
  using value_type = T;
  T* p;
  T& operator*() const { return *p; }
  RawIt& operator++() {
    ++p;
    return *this;
  }
  RawIt& operator--() {
    --p;
    return *this;
  }
  bool operator!=(const RawIt& o) const { return p != o.p; }
};

constexpr std::size_t kMax = 4096;
Double g_boxed[kMax];

}  // namespace

double BENCH_CAT(Workload, BENCH_VARIANT)(const double* data, std::size_t n) {
  if (n > kMax) n = kMax;
  double total = 0;
  // 0: raw pointers, plain loop.
  double s0 = 0;
  for (std::size_t i = 0; i < n; ++i) s0 += data[i];
  total += s0;
  // 1: raw pointers through Accumulate and a functor.
  total += Accumulate(data, data + n, 0.0, Plus<double>());
  // 2: boxed values.
  for (std::size_t i = 0; i < n; ++i) g_boxed[i] = Double(data[i]);
  total += Accumulate(g_boxed, g_boxed + n, Double(), Plus<Double>()).value;
  // 3: boxed values through an iterator class.
  using P = Pointer<Double>;
  total += Accumulate(P(g_boxed), P(g_boxed + n), Double(), Plus<Double>()).value;
  // 4: reverse iterator of raw pointer, boxed values.
  using RR = Reverse<RawIt<Double>>;
  total += Accumulate(RR(RawIt<Double>{g_boxed + n}), RR(RawIt<Double>{g_boxed}), Double(),
                      Plus<Double>())
               .value;
  // 5: reverse iterator of the iterator class.
  using RP = Reverse<P>;
  total += Accumulate(RP(P(g_boxed + n)), RP(P(g_boxed)), Double(), Plus<Double>()).value;
  // 6: reverse of reverse of the iterator class.
  using RRP = Reverse<RP>;
  total += Accumulate(RRP(RP(P(g_boxed))), RRP(RP(P(g_boxed + n))), Double(),
                      Plus<Double>())
               .value;
  return total;
}
