# (e) A call-through spy: the real function runs, the test checks its arguments.
mockitnow_add_example(example_spy
  SOURCES audit_log.cpp accounts.cpp
  TESTS test_accounts.cpp)
