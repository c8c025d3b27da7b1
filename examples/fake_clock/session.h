// A login session that expires after a period of inactivity.
#ifndef EXAMPLES_FAKE_CLOCK_SESSION_H_
#define EXAMPLES_FAKE_CLOCK_SESSION_H_

class Session {
 public:
  explicit Session(long long idle_timeout_ms);  // reads the clock
  void Touch();                                 // activity: reads the clock
  bool Expired() const;                         // reads the clock

 private:
  long long idle_timeout_ms_;
  long long last_activity_ms_;
};

#endif  // EXAMPLES_FAKE_CLOCK_SESSION_H_
