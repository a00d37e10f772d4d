# The benchmarks `slipstream bench` runs; each module's cases live in <module>_bench.cc.
slipstream_library(bench
  SOURCES bench_registry.cc track_bench.cc sim_bench.cc lidar_bench.cc perception_bench.cc raceline_bench.cc mpc_bench.cc
          planner_bench.cc dds_bench.cc
  DEPS slipstream_track slipstream_sim slipstream_io slipstream_perception slipstream_raceline
       slipstream_control slipstream_stack slipstream_race slipstream_dds benchmark::benchmark)
target_include_directories(slipstream_bench PUBLIC ${PROJECT_SOURCE_DIR})
# The six TUM tracks the raceline benchmark solves, unless $SLIPSTREAM_TRACKS_DIR says otherwise.
target_compile_definitions(slipstream_bench PRIVATE
    SLIPSTREAM_DEFAULT_TRACKS_DIR="${PROJECT_SOURCE_DIR}/../shared/data/tracks"
    SLIPSTREAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
