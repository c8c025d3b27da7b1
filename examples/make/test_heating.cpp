// The test of the make + pkg-config example: a plain main() without a test
// framework. A MockItNow failure is printed and makes the process exit 1.
#include <MockItNow/MockItNow.h>

#include <cstdio>

#include "sensor.h"

int main() {
  MockItNow::Mocker mocker;
  REGISTER(ReadTemperature);
  RECORD {
    EXPECT_RETURN(ReadTemperature(1), 18);
    EXPECT_RETURN(ReadTemperature(1), 23);
  }
  bool cold = false, warm = true;
  REPLAY {
    cold = ShouldHeat(1, 21);
    warm = ShouldHeat(1, 21);
  }
  if (!cold || warm) {
    std::puts("FAILED: ShouldHeat did not follow the mocked sensor");
    return 1;
  }
  std::puts("test_heating: passed");
  return 0;
}
