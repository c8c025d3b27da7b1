# (f) The same test with MockItNow and with Google Mock.
#
# Legacy code, tested unchanged with MockItNow: only instrumented.
add_library(example_pricing_legacy STATIC exchange_rates.cpp pricing.cpp)
target_include_directories(example_pricing_legacy PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
mockitnow_instrument(example_pricing_legacy)

# The refactor Google Mock needs: an interface and dependency injection. Not
# instrumented; it reuses the real ExchangeRates::Get in production.
add_library(example_pricing_di STATIC pricing_di.cpp)
target_link_libraries(example_pricing_di PUBLIC example_pricing_legacy)

mockitnow_add_gtest(example_gmock_comparison_test
  SOURCES test_pricing_mockitnow.cpp test_pricing_gmock.cpp
  LIBS example_pricing_legacy example_pricing_di GTest::gmock
  LABELS examples)
