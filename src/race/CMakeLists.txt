# The composition root: what a race takes (RaceConfig), the car's limits as the stack's
# parameters, running a race and its free lap, the result, the recorder and the sweep.
# The version `slipstream --version`, the sweep's rows and the caches carry: the project's and the
# commit the build was made from (git describe: "-dirty" with uncommitted changes to tracked
# files), written at build time rather than at configure time, so that a rebuild after a commit
# does not keep the old commit.
set(slipstream_generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(slipstream_version_header
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DOUTPUT=${slipstream_generated}/slipstream_version.h
            -DPROJECT_VERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
    BYPRODUCTS ${slipstream_generated}/slipstream_version.h
    COMMENT "slipstream version from git describe" VERBATIM)
file(MAKE_DIRECTORY ${slipstream_generated})
add_library(slipstream_version INTERFACE)
add_dependencies(slipstream_version slipstream_version_header)
target_include_directories(slipstream_version INTERFACE ${slipstream_generated})

slipstream_library(race
  SOURCES vehicle_limits.cc race_config.cc config_loader.cc score_json.cc race_summary.cc
          race_cache.cc race_recorder.cc race_runner.cc config_shorthands.cc process_pool.cc
          worker_pool.cc
          sweep_mpi.cc sweep.cc faults.cc race_env.cc vector_env.cc
  DEPS slipstream_stack slipstream_sim slipstream_io slipstream_control slipstream_raceline
       slipstream_data slipstream_version nlohmann_json::nlohmann_json MPI::MPI_CXX)

slipstream_test(vehicle_limits_test SOURCES vehicle_limits_test.cc DEPS slipstream_race)
slipstream_test(config_loader_test SOURCES config_loader_test.cc DEPS slipstream_race)
slipstream_test(process_pool_test SOURCES process_pool_test.cc DEPS slipstream_race)
slipstream_test(worker_pool_test SOURCES worker_pool_test.cc DEPS slipstream_race)
slipstream_test(race_cache_test SOURCES race_cache_test.cc DEPS slipstream_race)
slipstream_test(faults_test SOURCES faults_test.cc DEPS slipstream_race)
slipstream_test(race_faults_test SOURCES race_faults_test.cc DEPS slipstream_race)
slipstream_test(blind_zone_tracking_test SOURCES blind_zone_tracking_test.cc DEPS slipstream_race)
slipstream_test(race_craft_regression_test SOURCES race_craft_regression_test.cc DEPS slipstream_race)
slipstream_test(race_summary_test SOURCES race_summary_test.cc DEPS slipstream_race)
slipstream_test(track_lanes_test SOURCES track_lanes_test.cc DEPS slipstream_race)
slipstream_test(race_env_test SOURCES race_env_test.cc DEPS slipstream_race)
