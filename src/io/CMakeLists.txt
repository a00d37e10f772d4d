slipstream_library(io
  SOURCES yaml_reader.cc vehicle_yaml.cc vehicle_limits.cc scenario_yaml.cc pcd.cc
  DEPS slipstream_sim slipstream_raceline slipstream_track slipstream_data slipstream_common yaml-cpp fmt::fmt)

slipstream_test(vehicle_yaml_test SOURCES vehicle_yaml_test.cc DEPS slipstream_io)
slipstream_test(scenario_yaml_test SOURCES scenario_yaml_test.cc DEPS slipstream_io)
slipstream_test(pcd_test SOURCES pcd_test.cc DEPS slipstream_io)
slipstream_test(vehicle_limits_test SOURCES vehicle_limits_test.cc DEPS slipstream_io)
