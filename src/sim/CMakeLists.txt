slipstream_library(sim
  SOURCES vehicle_params.cc vehicle_model.cc npc.cc collision.cc race_judge.cc world.cc race_simulation.cc simulation.cc
          centerline_driver.cc scenario_generator.cc lidar_config.cc world_mesh.cc lidar.cc sensors.cc
          steady_state.cc
  DEPS slipstream_raceline slipstream_track slipstream_msgs slipstream_common fmt::fmt embree)

slipstream_test(vehicle_model_test SOURCES vehicle_model_test.cc DEPS slipstream_sim)
slipstream_test(steady_state_test SOURCES steady_state_test.cc DEPS slipstream_sim slipstream_raceline)
slipstream_test(npc_test SOURCES npc_test.cc DEPS slipstream_sim slipstream_track_test_support)
slipstream_test(collision_test SOURCES collision_test.cc DEPS slipstream_sim)
slipstream_test(race_judge_test SOURCES race_judge_test.cc DEPS slipstream_sim slipstream_track_test_support)
slipstream_test(world_test SOURCES world_test.cc DEPS slipstream_sim slipstream_track_test_support)
slipstream_test(scenario_generator_test SOURCES scenario_generator_test.cc DEPS slipstream_sim)
slipstream_test(lidar_test SOURCES lidar_test.cc DEPS slipstream_sim slipstream_track_test_support)
slipstream_test(race_simulation_test SOURCES race_simulation_test.cc DEPS slipstream_sim slipstream_track_test_support)
