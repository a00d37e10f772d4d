# `import slipstream` (docs/python.md): the C++ core as an extension module, `_core`, inside the
# pure-Python package python/slipstream/, both laid out in build/python/slipstream/ so that
# PYTHONPATH=build/python imports it.
set(slipstream_python_dir ${PROJECT_BINARY_DIR}/python/slipstream)

pybind11_add_module(slipstream_python MODULE NO_EXTRAS
  src/module.cc src/track_bindings.cc src/raceline_bindings.cc src/race_bindings.cc
  src/env_bindings.cc)
target_include_directories(slipstream_python PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(slipstream_python PRIVATE ${SLIPSTREAM_WARNINGS})
target_link_libraries(slipstream_python PRIVATE slipstream_race slipstream_raceline slipstream_track
                      slipstream_io fmt::fmt)
set_target_properties(slipstream_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${slipstream_python_dir})

# The package's Python files, copied beside the module at every build.
file(GLOB slipstream_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/slipstream/*.py)
set(slipstream_python_copies)
foreach(source ${slipstream_python_sources})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${slipstream_python_dir}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${slipstream_python_dir}/${name}
                     DEPENDS ${source} VERBATIM)
  list(APPEND slipstream_python_copies ${slipstream_python_dir}/${name})
endforeach()
add_custom_target(slipstream_python_package ALL DEPENDS ${slipstream_python_copies})
add_dependencies(slipstream_python slipstream_python_package)

# build/python/python: the interpreter the module was built for, with the package on its path
# (so that `build/python/python script.py` works whatever python3 comes first on PATH).
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/python/python
     CONTENT "#!/bin/sh\n# Written by CMake (python/CMakeLists.txt).\nPYTHONPATH=\"${PROJECT_BINARY_DIR}/python\${PYTHONPATH:+:\$PYTHONPATH}\" exec \"${Python3_EXECUTABLE}\" \"\$@\"\n"
     @ONLY)
file(CHMOD ${PROJECT_BINARY_DIR}/python/python
     PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

if(SLIPSTREAM_BUILD_TESTS)
  add_test(NAME python_test
           COMMAND ${Python3_EXECUTABLE} -m unittest discover -v -s ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  set_tests_properties(python_test PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SLIPSTREAM_SOURCE_DIR=${PROJECT_SOURCE_DIR};SLIPSTREAM_BINARY=${PROJECT_BINARY_DIR}/slipstream")
  # The README's example: a pure-pursuit driver in Python finishes the training race.
  add_test(NAME python_example_test
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/examples/pure_pursuit.py)
  set_tests_properties(python_example_test PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
                       PASS_REGULAR_EXPRESSION "finished True")
endif()
