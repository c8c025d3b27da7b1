// Code under test for test_params: one function per way of passing an
// argument, and callers that pass them from compiled code.
#ifndef MOCKITNOW_TESTS_CUT_PARAMS_H_
#define MOCKITNOW_TESTS_CUT_PARAMS_H_

#include <cstdint>
#include <memory>
#include <string>

struct Point {       // 8 bytes: one register
  int x, y;
  bool operator==(const Point& o) const { return x == o.x && y == o.y; }
};
struct Span {        // 16 bytes, doubles: two SSE registers
  double lo, hi;
  bool operator==(const Span& o) const { return lo == o.lo && hi == o.hi; }
};
struct Block {       // 48 bytes: passed in memory on the stack
  long v[6];
  bool operator==(const Block& o) const {
    for (int i = 0; i < 6; ++i)
      if (v[i] != o.v[i]) return false;
    return true;
  }
};
// Non-trivial destructor: passed by invisible reference, destroyed by the caller.
struct Tracked {
  static int alive;
  int id;
  explicit Tracked(int i) : id(i) { ++alive; }
  Tracked(const Tracked& o) : id(o.id) { ++alive; }
  ~Tracked() { --alive; }
  bool operator==(const Tracked& o) const { return id == o.id; }
};

namespace Par {
long Widths(std::int8_t a, std::uint8_t b, std::int16_t c, std::uint16_t d, std::int32_t e,
            std::uint32_t f, std::int64_t g, bool h);   // sum, h adds 1000
int Deref(const int* p);                    // *p
void Bump(int& x);                          // ++x
std::size_t Length(const std::string& s);   // s.size()
std::string Sink(std::string&& s);          // moves s out, returns it
int Own(std::unique_ptr<int> p);            // *p, or -1
int Manhattan(Point p);                     // |x| + |y|
double Width(Span s);                       // hi - lo
long BlockSum(Block b);                     // sum of v
int TrackedId(Tracked t);                   // t.id
bool Divide(int a, int b, int* quotient, int* remainder);  // false if b == 0
void Split(const std::string& s, std::string& head, std::string& tail);  // at the first ' '
// 8 integers (2 on the stack) and 10 doubles (2 on the stack).
double Many(int i1, int i2, int i3, int i4, int i5, int i6, int i7, int i8, double d1,
            double d2, double d3, double d4, double d5, double d6, double d7, double d8,
            double d9, double d10);
// Mixed: a float, a long double (always on the stack), a struct on the stack.
long double Mixed(float f, long double ld, Block b, int i, Span s);
}  // namespace Par

namespace ParCallers {
long Widths();                          // Widths(-1, 255, -300, 60000, -70000, 4e9, -5e12, true)
int DerefOf(int v);                     // Deref(&v)
int BumpTwice(int start);               // Bump(x) twice, returns x
std::size_t LengthOf(const char* s);    // Length(std::string(s))
std::string SinkOf(const char* s);      // Sink(std::string(s))
int OwnOf(int v);                       // Own(make_unique(v))
int ManhattanOf(int x, int y);
double WidthOf(double lo, double hi);
long BlockSumOf(long base);             // Block{base, base+1, ...}
int TrackedOf(int id);                  // TrackedId(Tracked(id))
int DivideOr(int a, int b, int fallback);  // q * 1000 + r, or fallback
std::string SplitJoin(const std::string& s);  // tail + "|" + head
double ManyOf(int base);                // Many(base+1..base+8, base+0.5..base+9.5)
long double MixedOf();                  // Mixed(1.5f, 2.25L, Block{1..6}, 7, {8, 10})
}  // namespace ParCallers

#endif  // MOCKITNOW_TESTS_CUT_PARAMS_H_
