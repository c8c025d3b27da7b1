// The code under test of bench/compile-time: ten functions of the shapes
// legacy code has, as free functions (MockItNow, HippoMocks) and as an
// interface (Google Mock, trompeloeil, which cannot mock free functions).
// Declarations only: the benchmark compiles, it does not link.
#ifndef MOCKITNOW_BENCH_COMPILE_TIME_SUBJECTS_H_
#define MOCKITNOW_BENCH_COMPILE_TIME_SUBJECTS_H_

#include <string>

namespace ct {
int F0(int);
double F1(double);
bool F2(const std::string&);
int F3(int*);
std::string F4(int);
int F5(const char*);
long F6(long);
float F7(float);
unsigned F8(unsigned);
char F9(char);

struct Subjects {
  virtual ~Subjects() = default;
  virtual int F0(int) = 0;
  virtual double F1(double) = 0;
  virtual bool F2(const std::string&) = 0;
  virtual int F3(int*) = 0;
  virtual std::string F4(int) = 0;
  virtual int F5(const char*) = 0;
  virtual long F6(long) = 0;
  virtual float F7(float) = 0;
  virtual unsigned F8(unsigned) = 0;
  virtual char F9(char) = 0;
};
}  // namespace ct

#endif  // MOCKITNOW_BENCH_COMPILE_TIME_SUBJECTS_H_
