/* A ROS 2 driving stack written with Cyclone DDS alone: pure pursuit on a track's centreline
 * (`slipstream track export`) at a constant target speed. It answers each
 * /localization/kinematic_state message with an AckermannControlCommand on
 * /control/command/control_cmd stamped as the odometry (what `race --driver ros2` waits for in
 * lockstep), reads (and drops) the LiDAR so that the simulator sees a subscriber, and ends when
 * /race/score arrives.
 *
 * Usage: ros2_test_driver DOMAIN CENTRELINE_CSV SPEED STOP_AFTER TIMEOUT_S
 *   STOP_AFTER: stop answering after this many commands (0: never), to test the timeout.
 * Prints "commands N score T" and exits 0 when the score arrived, 1 when not, 2 on errors. */
#include <dds/dds.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "slipstream_ros2.h"

#define MAX_POINTS 100000

static double xs[MAX_POINTS], ys[MAX_POINTS];
static int n_points = 0;

static void Check(dds_entity_t e, const char* what) {
  if (e < 0) {
    fprintf(stderr, "ros2_test_driver: %s: %s\n", what, dds_strretcode(-e));
    exit(2);
  }
}

static dds_entity_t Reader(dds_entity_t pp, const dds_topic_descriptor_t* type, const char* name) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 10);
  const dds_entity_t topic = dds_create_topic(pp, type, name, NULL, NULL);
  Check(topic, name);
  const dds_entity_t reader = dds_create_reader(pp, topic, qos, NULL);
  Check(reader, name);
  dds_delete_qos(qos);
  return reader;
}

int main(int argc, char** argv) {
  if (argc != 6) {
    fprintf(stderr, "usage: ros2_test_driver DOMAIN CENTRELINE_CSV SPEED STOP_AFTER TIMEOUT_S\n");
    return 2;
  }
  FILE* csv = fopen(argv[2], "r");
  if (csv == NULL) {
    fprintf(stderr, "ros2_test_driver: %s: cannot be read\n", argv[2]);
    return 2;
  }
  char line[256];
  while (fgets(line, sizeof line, csv) != NULL && n_points < MAX_POINTS) {
    if (line[0] == '#') continue;
    if (sscanf(line, "%lf,%lf", &xs[n_points], &ys[n_points]) == 2) ++n_points;
  }
  fclose(csv);
  if (n_points < 10) {
    fprintf(stderr, "ros2_test_driver: %s: fewer than 10 points\n", argv[2]);
    return 2;
  }
  const double speed = atof(argv[3]);
  const long stop_after = atol(argv[4]);
  const double timeout = atof(argv[5]);

  const dds_entity_t pp = dds_create_participant((dds_domainid_t)atoi(argv[1]), NULL, NULL);
  Check(pp, "participant");
  const dds_entity_t odometry =
      Reader(pp, &nav_msgs_msg_dds__Odometry__desc, "rt/localization/kinematic_state");
  const dds_entity_t points =
      Reader(pp, &sensor_msgs_msg_dds__PointCloud2__desc, "rt/sensing/lidar/top/pointcloud_raw");
  const dds_entity_t score = Reader(pp, &slipstream_msgs_msg_dds__RaceScore__desc, "rt/race/score");
  dds_qos_t* wqos = dds_create_qos();
  dds_qset_reliability(wqos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(wqos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(wqos, DDS_HISTORY_KEEP_LAST, 10);
  const dds_entity_t command_topic =
      dds_create_topic(pp, &autoware_auto_control_msgs_msg_dds__AckermannControlCommand__desc,
                       "rt/control/command/control_cmd", NULL, NULL);
  Check(command_topic, "command topic");
  const dds_entity_t command = dds_create_writer(pp, command_topic, wqos, NULL);
  Check(command, "command writer");
  dds_delete_qos(wqos);

  long commands = 0;
  int nearest = -1;
  const dds_time_t start = dds_time();
  for (;;) {
    if ((double)(dds_time() - start) * 1e-9 > timeout) break;
    void* s[1] = {NULL};
    dds_sample_info_t info[1];
    dds_return_t k = dds_take(score, s, info, 1, 1);
    if (k > 0) {
      const double t = info[0].valid_data ? ((slipstream_msgs_msg_dds__RaceScore_*)s[0])->time : -1;
      dds_return_loan(score, s, k);
      if (t >= 0) {
        printf("commands %ld score %.3f\n", commands, t);
        dds_delete(pp);
        return 0;
      }
    }
    s[0] = NULL;
    while ((k = dds_take(points, s, info, 1, 1)) > 0) {
      dds_return_loan(points, s, k);
      s[0] = NULL;
    }
    s[0] = NULL;
    k = dds_take(odometry, s, info, 1, 1);
    if (k <= 0) {
      dds_sleepfor(DDS_USECS(100));
      continue;
    }
    if (!info[0].valid_data) {
      dds_return_loan(odometry, s, k);
      continue;
    }
    const nav_msgs_msg_dds__Odometry_* o = s[0];
    const double x = o->pose.pose.position.x, y = o->pose.pose.position.y;
    const double qz = o->pose.pose.orientation.z, qw = o->pose.pose.orientation.w;
    const double yaw = 2.0 * atan2(qz, qw);
    const double v = o->twist.twist.linear.x;
    autoware_auto_control_msgs_msg_dds__AckermannControlCommand_ c;
    memset(&c, 0, sizeof c);
    c.stamp.sec = o->header.stamp.sec;
    c.stamp.nanosec = o->header.stamp.nanosec;
    dds_return_loan(odometry, s, k);
    if (stop_after > 0 && commands >= stop_after) continue;

    /* The nearest centreline point (a window around the last one after the first search). */
    int best = nearest < 0 ? 0 : nearest;
    double best_d = 1e300;
    const int from = nearest < 0 ? 0 : nearest - 50, to = nearest < 0 ? n_points : nearest + 50;
    for (int i = from; i < to; ++i) {
      const int j = ((i % n_points) + n_points) % n_points;
      const double d = (xs[j] - x) * (xs[j] - x) + (ys[j] - y) * (ys[j] - y);
      if (d < best_d) {
        best_d = d;
        best = j;
      }
    }
    nearest = best;
    /* Pure pursuit: the point a lookahead ahead along the line (knots ~1 m apart). */
    const double lookahead = fmax(15.0, 0.8 * v);
    const int ahead = (best + (int)lookahead) % n_points;
    const double dx = xs[ahead] - x, dy = ys[ahead] - y;
    const double alpha = atan2(dy, dx) - yaw;
    const double wheelbase = 3.0;
    c.lateral.steering_tire_angle = (float)atan2(2.0 * wheelbase * sin(alpha), lookahead);
    c.longitudinal.speed = (float)speed;
    c.longitudinal.acceleration = (float)fmax(-6.0, fmin(3.0, 1.5 * (speed - v)));
    c.lateral.stamp = c.stamp;
    c.longitudinal.stamp = c.stamp;
    Check(dds_write(command, &c), "write");
    ++commands;
  }
  printf("commands %ld score none\n", commands);
  dds_delete(pp);
  return 1;
}
