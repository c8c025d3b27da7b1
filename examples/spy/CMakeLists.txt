# (e) A call-through spy: the real function runs, the test checks its arguments.
add_library(example_spy STATIC audit_log.cpp accounts.cpp)
target_include_directories(example_spy PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
mockitnow_instrument(example_spy)

mockitnow_add_gtest(example_spy_test
  SOURCES test_accounts.cpp
  LIBS example_spy
  LABELS examples)
