# (a) A free function in another translation unit that reads a config file.
add_library(example_config_file STATIC config.cpp server_settings.cpp)
target_include_directories(example_config_file PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
mockitnow_instrument(example_config_file)

mockitnow_add_gtest(example_config_file_test
  SOURCES test_server_settings.cpp
  LIBS example_config_file
  LABELS examples)
