add_executable(slipstream main.cc track_source.cc track_command.cc bench_command.cc sim_command.cc
                          scenario_command.cc score_json.cc lidar_command.cc race_recorder.cc sweep_command.cc
                          perception_eval_command.cc raceline_command.cc race_command.cc)
target_include_directories(slipstream PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_compile_options(slipstream PRIVATE ${SLIPSTREAM_WARNINGS})
target_link_libraries(slipstream PRIVATE slipstream_track slipstream_io slipstream_sim slipstream_eval slipstream_raceline slipstream_stack slipstream_race slipstream_bench CLI11::CLI11 fmt::fmt
                      nlohmann_json::nlohmann_json MPI::MPI_CXX)
# The executable sits at build/slipstream.
set_target_properties(slipstream PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# The version `slipstream --version`, the sweep's rows and the free-lap cache carry: the project's
# and the commit the build was made from (git describe: "-dirty" with uncommitted changes to
# tracked files), written at build time rather than at configure time, so that a rebuild after a
# commit does not keep the old commit.
set(slipstream_generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(slipstream_version
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DOUTPUT=${slipstream_generated}/slipstream_version.h
            -DPROJECT_VERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
    BYPRODUCTS ${slipstream_generated}/slipstream_version.h
    COMMENT "slipstream version from git describe" VERBATIM)
file(MAKE_DIRECTORY ${slipstream_generated})
add_dependencies(slipstream slipstream_version)
target_include_directories(slipstream PRIVATE ${slipstream_generated})
