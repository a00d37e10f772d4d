add_executable(slipstream main.cc command_line.cc sweep_worker_command.cc track_source.cc track_command.cc bench_command.cc sim_command.cc
                          scenario_command.cc lidar_command.cc sweep_command.cc sweep_report_command.cc
                          perception_eval_command.cc line_output.cc raceline_command.cc laptime_command.cc
                          race_command.cc race_ros2.cc ros2_idl_command.cc stack_command.cc ggv_command.cc)
target_include_directories(slipstream PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_compile_options(slipstream PRIVATE ${SLIPSTREAM_WARNINGS})
target_link_libraries(slipstream PRIVATE slipstream_track slipstream_io slipstream_sim slipstream_eval slipstream_raceline slipstream_stack slipstream_race slipstream_dds slipstream_bench CLI11::CLI11 fmt::fmt
                      nlohmann_json::nlohmann_json MPI::MPI_CXX slipstream_version)
# The executable sits at build/slipstream.
set_target_properties(slipstream PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
