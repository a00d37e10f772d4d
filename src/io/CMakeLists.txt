slipstream_library(io
  SOURCES yaml_reader.cc config_yaml.cc vehicle_yaml.cc scenario_yaml.cc pcd.cc mcap_writer.cc ggv_csv.cc
          ros2_messages.cc ros2_decode.cc ros2_names.cc ros2_idl.cc race_report.cc results_db.cc
  DEPS slipstream_sim slipstream_track slipstream_msgs slipstream_data slipstream_common yaml-cpp fmt::fmt
       PkgConfig::ZSTD PkgConfig::LZ4 ZLIB::ZLIB slipstream_report_assets nlohmann_json::nlohmann_json
       SQLite::SQLite3)

slipstream_test(vehicle_yaml_test SOURCES vehicle_yaml_test.cc DEPS slipstream_io)
slipstream_test(ggv_csv_test SOURCES ggv_csv_test.cc DEPS slipstream_io)
slipstream_test(scenario_yaml_test SOURCES scenario_yaml_test.cc DEPS slipstream_io)
slipstream_test(pcd_test SOURCES pcd_test.cc DEPS slipstream_io)
slipstream_test(cdr_writer_test SOURCES cdr_writer_test.cc DEPS slipstream_io)
slipstream_test(mcap_writer_test SOURCES mcap_writer_test.cc DEPS slipstream_io)
slipstream_test(race_report_test SOURCES race_report_test.cc DEPS slipstream_io)
slipstream_test(results_db_test SOURCES results_db_test.cc DEPS slipstream_io)
slipstream_test(ros2_names_test SOURCES ros2_names_test.cc DEPS slipstream_io)
slipstream_test(ros2_idl_test SOURCES ros2_idl_test.cc DEPS slipstream_io)
slipstream_test(ros2_decode_test SOURCES ros2_decode_test.cc DEPS slipstream_io)
