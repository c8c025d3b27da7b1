# A project that uses an installed MockItNow, as a user's project would:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<MockItNow install prefix>
# The install test (examples/CMakeLists.txt, label `install`) builds and runs it.
cmake_minimum_required(VERSION 3.20)
project(MockItNowConsumer LANGUAGES CXX)

find_package(MockItNow CONFIG REQUIRED)  # MockItNow::MockItNow, mockitnow_instrument()

# The code under test, built with the hook.
add_library(greeting STATIC greeting.cpp directory.cpp)
target_include_directories(greeting PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
mockitnow_instrument(greeting)

# A test without Google Test: a MockItNow failure makes the process exit non-zero.
add_executable(consumer_test test_consumer.cpp)
target_link_libraries(consumer_test PRIVATE greeting MockItNow::MockItNow)

enable_testing()
add_test(NAME consumer_test COMMAND consumer_test)
