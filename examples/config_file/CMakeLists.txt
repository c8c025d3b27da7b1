# (a) A free function in another translation unit that reads a config file.
mockitnow_add_example(example_config_file
  SOURCES config.cpp server_settings.cpp
  TESTS test_server_settings.cpp)
