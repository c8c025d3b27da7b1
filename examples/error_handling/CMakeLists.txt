# (c) Make a dependency throw and check the code under test's error handling.
add_library(example_error_handling STATIC storage.cpp backup.cpp)
target_include_directories(example_error_handling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
mockitnow_instrument(example_error_handling)

mockitnow_add_gtest(example_error_handling_test
  SOURCES test_backup.cpp
  LIBS example_error_handling
  LABELS examples)
