slipstream_library(planning
  SOURCES ego_lane.cc lane_selector.cc lane_path.cc lateral_nudge.cc trajectory_publisher.cc race_lines.cc
          perceived_scan.cc planner.cc
  DEPS slipstream_perception slipstream_raceline slipstream_track slipstream_msgs slipstream_common
       fmt::fmt)

slipstream_test(lane_selector_test SOURCES lane_selector_test.cc DEPS slipstream_planning)
slipstream_test(trajectory_publisher_test SOURCES trajectory_publisher_test.cc
                DEPS slipstream_planning slipstream_track_test_support)
slipstream_test(lateral_nudge_test SOURCES lateral_nudge_test.cc DEPS slipstream_planning)
slipstream_test(planner_test SOURCES planner_test.cc
                DEPS slipstream_planning slipstream_track_test_support)
