# Direct expectations and default behaviour at registration: a fake clock.
add_library(example_fake_clock STATIC clock.cpp session.cpp)
target_include_directories(example_fake_clock PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
mockitnow_instrument(example_fake_clock)

mockitnow_add_gtest(example_fake_clock_test
  SOURCES test_session.cpp
  LIBS example_fake_clock
  LABELS examples)
