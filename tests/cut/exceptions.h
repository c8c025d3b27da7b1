// Code under test for test_exceptions: mocked leaves and several
// instrumented frames with destructors between them and the test.
#ifndef MOCKITNOW_TESTS_CUT_EXCEPTIONS_H_
#define MOCKITNOW_TESTS_CUT_EXCEPTIONS_H_

#include <string>

namespace Exc {
extern int g_unwound;  // Guard destructors run
struct Guard {
  ~Guard() { ++g_unwound; }
};
struct DiskFull {      // not derived from std::exception
  int code;
  std::string where;
};
struct Report {        // large: returned through sret
  long v[6];
};

int Leaf(int x);               // throws std::invalid_argument for x < 0, else x
void VoidLeaf(int x);          // nothing
Report MakeReport(int x);      // {x, ...}
int Calm(int x) noexcept;      // x

class Conn {
 public:
  int Send(const std::string& what);  // what.size()
};
}  // namespace Exc

// cut/exceptions_callers.cpp: frames between the test and the leaf.
namespace ExcCallers {
int Level3(int x);             // Guard; Level2(x) + 1
int Level2(int x);             // Guard; Level1(x) + 1
int Level1(int x);             // Guard; Leaf(x) + 1
int Level2Catching(int x);     // Guard; Level1(x), or -1 on std::exception
int VoidChain(int x);          // Guard; VoidLeaf(x); returns 7
long ReportChain(int x);       // Guard; MakeReport(x).v[0]
int SendChain(Exc::Conn& c);   // Guard; c.Send("ping")
int CalmChain(int x);          // Calm(x) * 2
}  // namespace ExcCallers

// cut/exceptions_same_tu.cpp: a MOCKITNOW_MOCKABLE callee and its caller.
namespace ExcSameTu {
int Probe(int x);              // x (MOCKITNOW_MOCKABLE)
int ProbeCaller(int x);        // Guard; Probe(x) + 1
}  // namespace ExcSameTu

#endif  // MOCKITNOW_TESTS_CUT_EXCEPTIONS_H_
