// Instrumented, -O2: five frames, each with a cleanup; L3 and L4 rethrow.
#include <exception>

#include "cut/exc.h"

namespace ex {

int g_unwound = 0;
int g_rethrown = 0;

namespace {
struct Frame {
  int* counter;
  ~Frame() { ++*counter; }
};
}  // namespace

__attribute__((noinline)) int L1(int x) {
  Frame f{&g_unwound};
  return Leaf(x) + 1;
}
__attribute__((noinline)) int L2(int x) {
  Frame f{&g_unwound};
  return L1(x) + 1;
}
__attribute__((noinline)) int L3(int x) {
  Frame f{&g_unwound};
  try {
    return L2(x) + 1;
  } catch (...) {
    ++g_rethrown;
    throw;
  }
}
__attribute__((noinline)) int L4(int x) {
  Frame f{&g_unwound};
  try {
    return L3(x) + 1;
  } catch (...) {
    ++g_rethrown;
    std::rethrow_exception(std::current_exception());
  }
}
__attribute__((noinline)) int L5(int x) {
  Frame f{&g_unwound};
  return L4(x) + 1;
}

}  // namespace ex
