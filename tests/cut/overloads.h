// Code under test for test_overloads: one overload set of each kind that
// REGISTER_OVERLOAD, SPY_OVERLOAD and MOCKITNOW_EXPECT_CALL_OVERLOAD must
// select from, and a static function reachable only through a pointer.
#ifndef MOCKITNOW_TESTS_CUT_OVERLOADS_H_
#define MOCKITNOW_TESTS_CUT_OVERLOADS_H_

// Each overload returns a different value, so a test sees which one ran.
struct Ovl {
  int Mixed(int x);                              // 10 + x
  template <class T>
  int Mixed(const T&, int y) { return -y; }     // a template in the same set
  int Cv(int x);                                 // 20 + x
  int Cv(int x) const;                           // 30 + x
  int Ref() &;                                   // 40
  int Ref() &&;                                  // 41
  int Nx(int x) noexcept;                        // 50 + x
  int Nx(double) noexcept;                       // 51
  static int Stat(int x);                        // 60 + x
  static int Stat(double);                       // 61
  template <class T>
  static int Stat(T*) { return 62; }
  static int Both(int x);                        // 90 + x: static...
  int Both(double) const;                        // 91: ...and a member, one set
};
int Pick(int x);                                 // 70 + x
int Pick(double);                                // 71
template <class T>
int Pick(T*) { return 72; }

// A function with internal linkage in overloads.cpp, and its address.
using HiddenFn = int (*)(int);
HiddenFn HiddenAddress();                        // the static Hidden: 80 + x

namespace OvlCallers {
int Mixed(int x);      // Ovl().Mixed(x)
int Cv(int x);         // a non-const Ovl's Cv(x)
int CvConst(int x);    // a const Ovl's Cv(x)
int RefL();            // an lvalue's Ref()
int RefR();            // Ovl().Ref()
int Nx(int x);         // Ovl().Nx(x)
int Stat(int x);       // Ovl::Stat(x)
int StatD();           // Ovl::Stat(0.5)
int Pick(int x);       // ::Pick(x)
int PickD();           // ::Pick(0.5)
int Hidden(int x);     // calls the static Hidden directly
int BothStatic(int x); // Ovl::Both(x)
int BothMember();      // a const Ovl's Both(0.5)
}  // namespace OvlCallers

#endif  // MOCKITNOW_TESTS_CUT_OVERLOADS_H_
