slipstream_library(perception
  SOURCES ray_ground_classifier.cc crop_box.cc lane_classifier.cc lane_occupancy.cc euclidean_cluster.cc
          pipeline.cc road_surface.cc map_ground.cc object_detector.cc assignment.cc
          object_tracker.cc kd_tree_cluster.cc singer_model.cc road_faces.cc
  DEPS slipstream_track slipstream_msgs fmt::fmt nanoflann::nanoflann)

slipstream_test(ray_ground_classifier_test SOURCES ray_ground_classifier_test.cc DEPS slipstream_perception)
slipstream_test(lane_classifier_test SOURCES lane_classifier_test.cc DEPS slipstream_perception slipstream_track_test_support)
slipstream_test(lane_occupancy_test SOURCES lane_occupancy_test.cc DEPS slipstream_perception)
slipstream_test(euclidean_cluster_test SOURCES euclidean_cluster_test.cc DEPS slipstream_perception)
slipstream_test(road_surface_test SOURCES road_surface_test.cc DEPS slipstream_perception slipstream_track_test_support)
slipstream_test(road_faces_test SOURCES road_faces_test.cc DEPS slipstream_perception)
slipstream_test(map_ground_test SOURCES map_ground_test.cc DEPS slipstream_perception slipstream_track_test_support)
slipstream_test(object_detector_test SOURCES object_detector_test.cc DEPS slipstream_perception slipstream_track_test_support)
slipstream_test(assignment_test SOURCES assignment_test.cc DEPS slipstream_perception)
slipstream_test(object_tracker_test SOURCES object_tracker_test.cc DEPS slipstream_perception slipstream_track_test_support)
slipstream_test(singer_model_test SOURCES singer_model_test.cc DEPS slipstream_perception)
