// The dependency to mock: it would talk to hardware.
#include "sensor.h"

int ReadTemperature(int id) { return id >= 0 ? -273 : -274; }
