# (b) A non-virtual member of a legacy class (a database handle).
add_library(example_legacy_database STATIC database.cpp invoices.cpp)
target_include_directories(example_legacy_database PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
mockitnow_instrument(example_legacy_database)

mockitnow_add_gtest(example_legacy_database_test
  SOURCES test_invoices.cpp
  LIBS example_legacy_database
  LABELS examples)
