/* A C platform API: results come back through out-pointers. */
#ifndef EXAMPLES_OUT_PARAMS_DISPLAY_H_
#define EXAMPLES_OUT_PARAMS_DISPLAY_H_

#include <stdbool.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Writes the window's client size in pixels; false if the window is gone. */
bool GetWindowSize(int window, int* width, int* height);

#ifdef __cplusplus
}
#endif

#endif /* EXAMPLES_OUT_PARAMS_DISPLAY_H_ */
