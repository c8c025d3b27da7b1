# Direct expectations and default behaviour at registration: a fake clock.
mockitnow_add_example(example_fake_clock
  SOURCES clock.cpp session.cpp
  TESTS test_session.cpp)
