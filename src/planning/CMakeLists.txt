slipstream_library(planning
  SOURCES ego_lane.cc lane_selector.cc lane_path.cc lateral_nudge.cc trajectory_publisher.cc race_lines.cc
          perceived_scan.cc planner.cc line_table.cc lateral_plan.cc traffic_rollout.cc
          predictive_planner.cc
  DEPS slipstream_perception slipstream_raceline slipstream_track slipstream_msgs slipstream_common
       fmt::fmt)

if(SLIPSTREAM_BUILD_TESTS)
  # A straight LineTable for the unit tests of the predictive planner's parts; the test oval with
  # the planner's lines.
  slipstream_library(planning_test_support SOURCES test_line_table.cc test_planning.cc
                     DEPS slipstream_planning slipstream_track_test_support)
endif()

slipstream_test(lane_selector_test SOURCES lane_selector_test.cc DEPS slipstream_planning)
slipstream_test(trajectory_publisher_test SOURCES trajectory_publisher_test.cc
                DEPS slipstream_planning slipstream_track_test_support)
slipstream_test(lateral_nudge_test SOURCES lateral_nudge_test.cc DEPS slipstream_planning)
slipstream_test(planner_test SOURCES planner_test.cc DEPS slipstream_planning_test_support)

slipstream_test(lateral_plan_test SOURCES lateral_plan_test.cc
                DEPS slipstream_planning slipstream_planning_test_support)
slipstream_test(traffic_rollout_test SOURCES traffic_rollout_test.cc
                DEPS slipstream_planning slipstream_planning_test_support)
slipstream_test(predictive_planner_test SOURCES predictive_planner_test.cc
                DEPS slipstream_planning_test_support)
slipstream_test(line_table_test SOURCES line_table_test.cc DEPS slipstream_planning_test_support)
