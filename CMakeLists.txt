cmake_minimum_required(VERSION 3.25)
project(slipstream VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the simulator and the benchmarks are only meaningful optimised.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SLIPSTREAM_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(SLIPSTREAM_BUILD_TESTS "Build the unit tests" ON)

include(cmake/slipstream.cmake)

find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(pugixml REQUIRED)
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)  # Debian ships only a Find module
find_package(GeographicLib REQUIRED)
find_package(nanoflann REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(embree 3 REQUIRED)
find_package(benchmark REQUIRED)
if(SLIPSTREAM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  include(GoogleTest)
endif()

add_subdirectory(src/common)
add_subdirectory(src/geometry)
add_subdirectory(src/optim)
add_subdirectory(src/track)
add_subdirectory(src/raceline)
add_subdirectory(src/msgs)
add_subdirectory(src/sim)
add_subdirectory(src/perception)
add_subdirectory(src/eval)
add_subdirectory(src/io)
add_subdirectory(data)
add_subdirectory(bench)
add_subdirectory(src/cli)

if(SLIPSTREAM_BUILD_TESTS)
  add_test(NAME cli_test COMMAND ${PROJECT_SOURCE_DIR}/tests/cli_test.sh $<TARGET_FILE:slipstream>
                                 ${PROJECT_SOURCE_DIR})
endif()
