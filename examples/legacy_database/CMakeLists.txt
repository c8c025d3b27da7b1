# (b) A non-virtual member of a legacy class (a database handle).
mockitnow_add_example(example_legacy_database
  SOURCES database.cpp invoices.cpp
  TESTS test_invoices.cpp)
