// Code under test for test_members: static, non-virtual (const and not),
// virtual members, overloads and template instantiations.
#ifndef MOCKITNOW_TESTS_CUT_MEMBERS_H_
#define MOCKITNOW_TESTS_CUT_MEMBERS_H_

#include <string>

class Config {
 public:
  static int Port(const std::string& service);  // 80 for "http", else 0
  static int Instances();                        // 1
};

class Counter {
 public:
  explicit Counter(int start = 0) : value_(start) {}
  int Add(int n);          // value += n, returns the new value
  int Get() const;         // value
  void Reset();            // value = 0
  int value() const { return value_; }

 private:
  int value_;
};

class Shape {
 public:
  virtual ~Shape();
  virtual double Area() const = 0;
  virtual std::string Name() const;  // "shape"
};

class Square : public Shape {
 public:
  explicit Square(double side) : side_(side) {}
  double Area() const override;      // side * side
  std::string Name() const override; // "square"

 private:
  double side_;
};

class Circle : public Shape {
 public:
  explicit Circle(double r) : r_(r) {}
  double Area() const override;  // 3 * r * r
  // Name() is Shape's

 private:
  double r_;
};

// Its vtable is hidden: not in the dynamic symbol table even with exports.
class __attribute__((visibility("hidden"))) Hidden {
 public:
  virtual ~Hidden();
  virtual int Value() const;  // 5
};

// Two bases: a pointer to B's member seen through Both adjusts `this`.
struct BaseA {
  int a = 1;
  int GetA() const;  // a
};
struct BaseB {
  int b = 2;
  int GetB() const;  // b
};
struct Both : BaseA, BaseB {};

// Overloads.
namespace Parse {
int Value(int x);                   // x
int Value(const std::string& s);    // s.size()
int Value(double d);                // (int)(d * 10)
}  // namespace Parse

class Printer {
 public:
  std::string Print(int x) const;                // "int:<x>"
  std::string Print(const std::string& s) const; // "str:<s>"
  std::string Print(int x);                      // "mutable-int:<x>"
};

// Templates, instantiated explicitly in cut/members.cpp.
template <class T>
T Largest(T a, T b);
extern template int Largest<int>(int, int);
extern template double Largest<double>(double, double);

template <class T>
class Box {
 public:
  explicit Box(T v) : v_(v) {}
  T Get() const;
  void Set(T v);

 private:
  T v_;
};
extern template class Box<int>;
extern template class Box<std::string>;

// Defined in the header: the test TU's uninstrumented copy may win the link.
template <class T>
T Smallest(T a, T b) {
  return a < b ? a : b;
}

// Callers in cut/members_callers.cpp.
namespace MemberCallers {
int HttpPortPlus(int n);                       // Config::Port("http") + n
int AddTwice(Counter& c, int n);               // c.Add(n); return c.Add(n)
int GetPlusOne(const Counter& c);              // c.Get() + 1
double TotalArea(const Shape& a, const Shape& b);
std::string Describe(const Shape& s);          // s.Name() + "/" + area
int ParseAll();                                // Value(1) + Value("abc") + Value(0.5)
std::string PrintBoth(const Printer& p);       // Print(1) + "," + Print("x")
std::string PrintMutable(Printer& p);          // Print(2) on a non-const Printer
int LargestInt(int a, int b);
double LargestDouble(double a, double b);
int BoxRoundTrip(Box<int>& b, int v);          // b.Set(v); return b.Get()
std::string BoxString(const Box<std::string>& b);
int SmallestInt(int a, int b);                 // Smallest<int>
int SumAB(const Both& both);                   // GetA() + GetB()
int HiddenValue(const Hidden& h);              // h.Value()
}  // namespace MemberCallers

#endif  // MOCKITNOW_TESTS_CUT_MEMBERS_H_
