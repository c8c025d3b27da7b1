// Code under test: calls the C API with pointers to its locals.
#include "layout.h"

#include "display.h"

std::string ChooseLayout(int window) {
  int width = 0, height = 0;
  if (!GetWindowSize(window, &width, &height)) return "fallback";
  if (width < 800) return "compact";
  if (width >= 1600 && width > height) return "wide";
  return "regular";
}
