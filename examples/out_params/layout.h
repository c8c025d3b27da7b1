// Picks a UI layout from the size of a window.
#ifndef EXAMPLES_OUT_PARAMS_LAYOUT_H_
#define EXAMPLES_OUT_PARAMS_LAYOUT_H_

#include <string>

// "compact" below 800 px wide, "wide" from 1600 px in landscape, "regular"
// otherwise, "fallback" if the size is unknown.
std::string ChooseLayout(int window);

#endif  // EXAMPLES_OUT_PARAMS_LAYOUT_H_
