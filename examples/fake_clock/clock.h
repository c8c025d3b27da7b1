// Wall-clock access, called directly all over the legacy code base.
#ifndef EXAMPLES_FAKE_CLOCK_CLOCK_H_
#define EXAMPLES_FAKE_CLOCK_CLOCK_H_

namespace Clock {
long long NowMs();  // milliseconds since an arbitrary start
}  // namespace Clock

#endif  // EXAMPLES_FAKE_CLOCK_CLOCK_H_
