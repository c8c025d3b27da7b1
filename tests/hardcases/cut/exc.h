// Exceptions through instrumented frames. Built at -O2 on every leg.
#ifndef MOCKITNOW_TESTS_HARDCASES_CUT_EXC_H_
#define MOCKITNOW_TESTS_HARDCASES_CUT_EXC_H_

#include <stdexcept>
#include <string>

namespace ex {

// An exception type with a non-trivial copy: counts copies and live objects.
class CountedError : public std::runtime_error {
 public:
  CountedError(const std::string& what, int code)
      : std::runtime_error(what), code_(code), payload_(what + "/payload") {
    ++live;
  }
  CountedError(const CountedError& o)
      : std::runtime_error(o), code_(o.code_), payload_(o.payload_) {
    ++live;
    ++copies;
  }
  ~CountedError() override { --live; }
  int code() const { return code_; }
  const std::string& payload() const { return payload_; }
  static inline int live = 0;
  static inline int copies = 0;

 private:
  int code_;
  std::string payload_;
};

extern int g_unwound;   // destructors run in L1..L5 while unwinding
extern int g_rethrown;  // catch-and-rethrow handlers passed (L3, L4)

int Leaf(int x);             // exc_leaf.cpp: the mocked function
int L1(int x);               // L5 -> L4 -> L3 -> L2 -> L1 -> Leaf
int L2(int x);
int L3(int x);               // catch (...) { throw; }
int L4(int x);               // catch (...) { std::rethrow_exception(current) }
int L5(int x);
int NoexceptLeaf(int x) noexcept;

}  // namespace ex

#endif  // MOCKITNOW_TESTS_HARDCASES_CUT_EXC_H_
