# (d) A C-style API that returns results through out-pointers.
add_library(example_out_params STATIC display.c layout.cpp)
target_include_directories(example_out_params PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
mockitnow_instrument(example_out_params)  # C sources are instrumented too

mockitnow_add_gtest(example_out_params_test
  SOURCES test_layout.cpp
  LIBS example_out_params
  LABELS examples)
