/* The real implementation would ask the display server; there is none here. */
#include "display.h"

#include <stdlib.h>

bool GetWindowSize(int window, int* width, int* height) {
  if (window <= 0 || getenv("MOCKITNOW_EXAMPLE_DISPLAY") == NULL) return false;
  *width = 1024;
  *height = 768;
  return true;
}
