# (c) Make a dependency throw and check the code under test's error handling.
mockitnow_add_example(example_error_handling
  SOURCES storage.cpp backup.cpp
  TESTS test_backup.cpp)
