add_executable(slipstream main.cc track_source.cc track_command.cc bench_command.cc sim_command.cc
                          scenario_command.cc score_json.cc lidar_command.cc race_recorder.cc sweep_command.cc
                          perception_eval_command.cc raceline_command.cc race_command.cc)
target_include_directories(slipstream PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_compile_options(slipstream PRIVATE ${SLIPSTREAM_WARNINGS})
target_link_libraries(slipstream PRIVATE slipstream_track slipstream_io slipstream_sim slipstream_eval slipstream_raceline slipstream_stack slipstream_bench CLI11::CLI11 fmt::fmt
                      nlohmann_json::nlohmann_json MPI::MPI_CXX)
# The executable sits at build/slipstream.
set_target_properties(slipstream PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# The version rows of `slipstream sweep` carry: the project's and the commit it was configured at.
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE slipstream_commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT slipstream_commit)
  set(slipstream_commit "unknown")
endif()
target_compile_definitions(slipstream PRIVATE
    SLIPSTREAM_VERSION="${PROJECT_VERSION}+${slipstream_commit}")
