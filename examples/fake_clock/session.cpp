// Code under test: time-dependent, so untestable without controlling the clock.
#include "session.h"

#include "clock.h"

Session::Session(long long idle_timeout_ms)
    : idle_timeout_ms_(idle_timeout_ms), last_activity_ms_(Clock::NowMs()) {}

void Session::Touch() { last_activity_ms_ = Clock::NowMs(); }

bool Session::Expired() const {
  return Clock::NowMs() - last_activity_ms_ >= idle_timeout_ms_;
}
