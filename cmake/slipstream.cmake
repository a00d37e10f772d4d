# Project-wide compile settings and the helpers every module uses.

# Warnings are errors from day one, in our code only (not in the dependencies' headers).
set(SLIPSTREAM_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual -Werror)

# The fuzzing build (scripts/fuzz.sh): clang's coverage instrumentation for libFuzzer in every
# library, under the sanitizers; fuzz/ then links libFuzzer into its targets.
if(SLIPSTREAM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SLIPSTREAM_FUZZ needs clang (CXX=clang++-14): libFuzzer is part of clang")
  endif()
  set(SLIPSTREAM_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(SLIPSTREAM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# slipstream_library(NAME SOURCES ... DEPS ...): one static library per module, named slipstream_NAME,
# with src/ as its include root so headers are included as "geometry/vec2.h".
function(slipstream_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(slipstream_${name} STATIC ${ARG_SOURCES})
  target_include_directories(slipstream_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(slipstream_${name} PRIVATE ${SLIPSTREAM_WARNINGS})
  target_link_libraries(slipstream_${name} PUBLIC ${ARG_DEPS})
endfunction()

# slipstream_test(NAME SOURCES ... DEPS ...): one GoogleTest executable per concept, registered with
# CTest test by test. Each test links only the library it tests (and what that library needs).
function(slipstream_test name)
  if(NOT SLIPSTREAM_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${SLIPSTREAM_WARNINGS})
  target_compile_definitions(${name} PRIVATE
      SLIPSTREAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      SLIPSTREAM_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()
