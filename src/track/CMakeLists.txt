slipstream_library(track
  SOURCES track.cc track_builder.cc lane.cc tum_csv.cc lanelet2_map.cc builtin_tracks.cc
  DEPS slipstream_geometry slipstream_common slipstream_data fmt::fmt pugixml::pugixml
       ${GeographicLib_LIBRARIES})
target_include_directories(slipstream_track PRIVATE ${GeographicLib_INCLUDE_DIRS})

if(SLIPSTREAM_BUILD_TESTS)
  # Closed-form tracks shared by the unit tests of track/ and sim/.
  slipstream_library(track_test_support SOURCES test_tracks.cc DEPS slipstream_track)
endif()

slipstream_test(track_test SOURCES track_test.cc DEPS slipstream_track_test_support)
slipstream_test(track_builder_test SOURCES track_builder_test.cc DEPS slipstream_track slipstream_track_test_support)
slipstream_test(lane_test SOURCES lane_test.cc DEPS slipstream_track_test_support)
slipstream_test(tum_csv_test SOURCES tum_csv_test.cc DEPS slipstream_track)
slipstream_test(lanelet2_map_test SOURCES lanelet2_map_test.cc DEPS slipstream_track)
slipstream_test(builtin_tracks_test SOURCES builtin_tracks_test.cc DEPS slipstream_track)
