#include "cut/members.h"

int Config::Port(const std::string& service) { return service == "http" ? 80 : 0; }
int Config::Instances() { return 1; }

int Counter::Add(int n) { return value_ += n; }
int Counter::Get() const { return value_; }
void Counter::Reset() { value_ = 0; }

Shape::~Shape() = default;
std::string Shape::Name() const { return "shape"; }
double Square::Area() const { return side_ * side_; }
std::string Square::Name() const { return "square"; }
double Circle::Area() const { return 3 * r_ * r_; }

Hidden::~Hidden() = default;
int Hidden::Value() const { return 5; }

int BaseA::GetA() const { return a; }
int BaseB::GetB() const { return b; }

namespace Parse {
int Value(int x) { return x; }
int Value(const std::string& s) { return static_cast<int>(s.size()); }
int Value(double d) { return static_cast<int>(d * 10); }
}  // namespace Parse

std::string Printer::Print(int x) const { return "int:" + std::to_string(x); }
std::string Printer::Print(const std::string& s) const { return "str:" + s; }
std::string Printer::Print(int x) { return "mutable-int:" + std::to_string(x); }

template <class T>
T Largest(T a, T b) {
  return a < b ? b : a;
}
template int Largest<int>(int, int);
template double Largest<double>(double, double);

template <class T>
T Box<T>::Get() const {
  return v_;
}
template <class T>
void Box<T>::Set(T v) {
  v_ = v;
}
template class Box<int>;
template class Box<std::string>;
