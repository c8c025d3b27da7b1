# A project that uses MockItNow as a user's project would:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<MockItNow install prefix>
#   cmake -S . -B build -DCONSUMER_MOCKITNOW_SOURCE=<MockItNow sources>
#   cmake -S . -B build -DCONSUMER_MOCKITNOW_GIT=<git URL> [-DCONSUMER_MOCKITNOW_GIT_TAG=<commit>]
# The install test (examples/CMakeLists.txt, label `install`) builds and runs it.
cmake_minimum_required(VERSION 3.20)
project(MockItNowConsumer LANGUAGES CXX)

# MockItNow::MockItNow, mockitnow_instrument(), mockitnow_find_gtest(): from an
# install (find_package, the default), from its sources (add_subdirectory),
# or fetched from a git URL (FetchContent); the install test runs all three.
set(CONSUMER_MOCKITNOW_SOURCE "" CACHE PATH "add_subdirectory() MockItNow from here")
set(CONSUMER_MOCKITNOW_GIT "" CACHE STRING "FetchContent MockItNow from this git URL")
set(CONSUMER_MOCKITNOW_GIT_TAG "HEAD" CACHE STRING "... at this commit")
if(CONSUMER_MOCKITNOW_SOURCE)
  add_subdirectory(${CONSUMER_MOCKITNOW_SOURCE} mockitnow)
elseif(CONSUMER_MOCKITNOW_GIT)
  include(FetchContent)
  FetchContent_Declare(MockItNow GIT_REPOSITORY ${CONSUMER_MOCKITNOW_GIT}
                                 GIT_TAG ${CONSUMER_MOCKITNOW_GIT_TAG})
  FetchContent_MakeAvailable(MockItNow)
else()
  find_package(MockItNow CONFIG REQUIRED)
endif()

# The code under test, built with the hook. CONSUMER_SHARED builds it as a
# shared library: a DLL on Windows, into which mockitnow_instrument() links
# MockItNow::Hook (the test executable keeps MockItNow::MockItNow).
option(CONSUMER_SHARED "The code under test as a shared library (DLL)" OFF)
if(CONSUMER_SHARED)
  add_library(greeting SHARED greeting.cpp directory.cpp)
else()
  add_library(greeting STATIC greeting.cpp directory.cpp)
endif()
target_include_directories(greeting PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
mockitnow_instrument(greeting)

# A test without Google Test: a MockItNow failure makes the process exit non-zero.
add_executable(consumer_test test_consumer.cpp)
target_link_libraries(consumer_test PRIVATE greeting MockItNow::MockItNow)

enable_testing()
add_test(NAME consumer_test COMMAND consumer_test)

# With Google Test, from the installed package's mockitnow_find_gtest():
# the system's on 64-bit, built from /usr/src/googletest for a 32-bit target.
option(CONSUMER_WITH_GTEST "Also build a Google Test test" OFF)
if(CONSUMER_WITH_GTEST)
  mockitnow_find_gtest()
  add_executable(consumer_gtest test_consumer_gtest.cpp)
  target_link_libraries(consumer_gtest PRIVATE greeting MockItNow::MockItNow GTest::gtest_main)
  target_compile_definitions(consumer_gtest PRIVATE
    CONSUMER_POINTER_SIZE=${CMAKE_SIZEOF_VOID_P})
  add_test(NAME consumer_gtest COMMAND consumer_gtest)
endif()
