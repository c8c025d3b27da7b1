// The real clock.
#include "clock.h"

#include <chrono>

namespace Clock {

long long NowMs() {
  using namespace std::chrono;
  return duration_cast<milliseconds>(steady_clock::now().time_since_epoch()).count();
}

}  // namespace Clock
