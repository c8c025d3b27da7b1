// The logic under test: calls ReadTemperature() from another file.
#include "sensor.h"

bool ShouldHeat(int id, int target) { return ReadTemperature(id) < target; }
