# (d) A C-style API that returns results through out-pointers.
mockitnow_add_example(example_out_params
  SOURCES display.c layout.cpp  # C sources are instrumented too
  TESTS test_layout.cpp)
