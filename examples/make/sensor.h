// Code under test of the make + pkg-config example: a heating controller
// (heating.cpp) that reads a sensor (sensor.cpp) no test machine has.
#ifndef MOCKITNOW_EXAMPLES_MAKE_SENSOR_H_
#define MOCKITNOW_EXAMPLES_MAKE_SENSOR_H_

// Degrees Celsius from sensor `id` (real hardware: -273 without it).
int ReadTemperature(int id);

// True when sensor `id` reads below `target`.
bool ShouldHeat(int id, int target);

#endif  // MOCKITNOW_EXAMPLES_MAKE_SENSOR_H_
