/* A ROS 2 subscriber written with Cyclone DDS alone (no slipstream code, no Fast-DDS): it
 * subscribes to every topic `slipstream race --ros2` publishes, by the ROS 2 topic and type
 * names (rt/..., pkg::msg::dds_::Type_) with the QoS a ROS 2 node would use, decodes each
 * sample with types idlc generated from `slipstream ros2-idl`, and prints what it received as
 * one JSON object. It ends when /race/score arrives (and a moment to drain) or after a timeout.
 *
 * Usage: ros2_echo DOMAIN TIMEOUT_S NPCS, NPCS 1 to also read /npc/npc1/odometry, 0 not.
 * Exit: 0 when the score arrived, 1 when not, 2 on bad usage or a DDS error. */
#include <dds/dds.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "slipstream_ros2.h"

enum Qos { kDefault, kSensor, kClock, kTf, kLatched };

struct Topic {
  const char* name;
  const dds_topic_descriptor_t* type;
  enum Qos qos;
  dds_entity_t reader;
  long count;
};

static double Seconds(const builtin_interfaces_msg_dds__Time_* t) {
  return (double)t->sec + 1e-9 * (double)t->nanosec;
}

static void Check(dds_entity_t e, const char* what) {
  if (e < 0) {
    fprintf(stderr, "ros2_echo: %s: %s\n", what, dds_strretcode(-e));
    exit(2);
  }
}

int main(int argc, char** argv) {
  if (argc != 4) {
    fprintf(stderr, "usage: ros2_echo DOMAIN TIMEOUT_S NPCS\n");
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[1]);
  const double timeout = atof(argv[2]);
  const int npcs = atoi(argv[3]);
  struct Topic topics[] = {
      {"rt/clock", &rosgraph_msgs_msg_dds__Clock__desc, kClock, 0, 0},
      {"rt/sensing/lidar/points", &sensor_msgs_msg_dds__PointCloud2__desc, kSensor, 0, 0},
      {"rt/localization/odometry", &nav_msgs_msg_dds__Odometry__desc, kDefault, 0, 0},
      {"rt/tf", &tf2_msgs_msg_dds__TFMessage__desc, kTf, 0, 0},
      {"rt/perception/lane_occupancy", &slipstream_msgs_msg_dds__LaneOccupancy__desc, kDefault, 0,
       0},
      {"rt/planning/lane_decision", &slipstream_msgs_msg_dds__LaneDecision__desc, kDefault, 0, 0},
      {"rt/planning/trajectory", &autoware_auto_planning_msgs_msg_dds__Trajectory__desc, kDefault,
       0, 0},
      {"rt/control/command", &autoware_auto_control_msgs_msg_dds__AckermannControlCommand__desc,
       kDefault, 0, 0},
      {"rt/markers", &visualization_msgs_msg_dds__MarkerArray__desc, kDefault, 0, 0},
      {"rt/markers/track", &visualization_msgs_msg_dds__MarkerArray__desc, kLatched, 0, 0},
      {"rt/race/score", &slipstream_msgs_msg_dds__RaceScore__desc, kDefault, 0, 0},
      {"rt/perception/object_recognition/tracking/objects",
       &autoware_auto_perception_msgs_msg_dds__TrackedObjects__desc, kDefault, 0, 0},
      {"rt/perception/object_recognition/objects",
       &autoware_auto_perception_msgs_msg_dds__PredictedObjects__desc, kDefault, 0, 0},
      {"rt/npc/npc1/odometry", &nav_msgs_msg_dds__Odometry__desc, kDefault, 0, 0},
  };
  const int n = (int)(sizeof topics / sizeof topics[0]) - (npcs > 0 ? 0 : 1);

  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  Check(participant, "participant");
  for (int i = 0; i < n; ++i) {
    dds_qos_t* qos = dds_create_qos();
    const int reliable = topics[i].qos != kSensor && topics[i].qos != kClock;
    dds_qset_reliability(qos, reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
                         DDS_SECS(1));
    dds_qset_durability(
        qos, topics[i].qos == kLatched ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
    dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
    const dds_entity_t topic =
        dds_create_topic(participant, topics[i].type, topics[i].name, NULL, NULL);
    Check(topic, topics[i].name);
    topics[i].reader = dds_create_reader(participant, topic, qos, NULL);
    Check(topics[i].reader, topics[i].name);
    dds_delete_qos(qos);
  }

  /* What is decoded, for the checks of tests/dds_live_test.sh. */
  double clock_last = -1.0, clock_backwards = 0.0;
  long cloud_width = -1, cloud_point_step = -1, cloud_data = -1;
  char cloud_fields[256] = "";
  double odom_t = -1.0, odom_x = 0.0, odom_y = 0.0, odom_qz = 0.0, odom_qw = 0.0;
  char odom_frame[64] = "", odom_child[64] = "";
  long tf_transforms = -1;
  long traj_points = -1;
  double steer_max = 0.0;
  long track_markers = -1;
  long tracked_max = 0, predicted_path_max = 0;
  double score_time = -1.0;
  int score_finished = -1, score_contacts = -1, score_npcs = -1;
  char decision_selected[64] = "";

  const dds_time_t start = dds_time();
  dds_time_t score_at = 0;
  for (;;) {
    const dds_time_t now = dds_time();
    if ((double)(now - start) * 1e-9 > timeout) break;
    if (score_at != 0 && now - score_at > DDS_MSECS(500)) break;
    int got = 0;
    for (int i = 0; i < n; ++i) {
      void* samples[1] = {NULL};
      dds_sample_info_t info[1];
      const dds_return_t k = dds_take(topics[i].reader, samples, info, 1, 1);
      if (k < 0) Check(k, "take");
      if (k == 0) continue;
      got = 1;
      if (info[0].valid_data) {
        topics[i].count++;
        const void* s = samples[0];
        const char* name = topics[i].name;
        if (strcmp(name, "rt/clock") == 0) {
          const double t = Seconds(&((const rosgraph_msgs_msg_dds__Clock_*)s)->clock);
          if (t < clock_last) clock_backwards = clock_last - t;
          clock_last = t;
        } else if (strcmp(name, "rt/sensing/lidar/points") == 0 && cloud_width < 0) {
          const sensor_msgs_msg_dds__PointCloud2_* c = s;
          cloud_width = c->width;
          cloud_point_step = c->point_step;
          cloud_data = c->data._length;
          for (uint32_t f = 0; f < c->fields._length; ++f) {
            strncat(cloud_fields, c->fields._buffer[f].name,
                    sizeof cloud_fields - strlen(cloud_fields) - 2);
            strcat(cloud_fields, f + 1 < c->fields._length ? "," : "");
          }
        } else if (strcmp(name, "rt/localization/odometry") == 0) {
          const nav_msgs_msg_dds__Odometry_* o = s;
          odom_t = Seconds(&o->header.stamp);
          odom_x = o->pose.pose.position.x;
          odom_y = o->pose.pose.position.y;
          odom_qz = o->pose.pose.orientation.z;
          odom_qw = o->pose.pose.orientation.w;
          snprintf(odom_frame, sizeof odom_frame, "%s", o->header.frame_id);
          snprintf(odom_child, sizeof odom_child, "%s", o->child_frame_id);
        } else if (strcmp(name, "rt/tf") == 0) {
          tf_transforms = ((const tf2_msgs_msg_dds__TFMessage_*)s)->transforms._length;
        } else if (strcmp(name, "rt/planning/trajectory") == 0) {
          traj_points =
              ((const autoware_auto_planning_msgs_msg_dds__Trajectory_*)s)->points._length;
        } else if (strcmp(name, "rt/control/command") == 0) {
          const double a =
              fabs(((const autoware_auto_control_msgs_msg_dds__AckermannControlCommand_*)s)
                       ->lateral.steering_tire_angle);
          if (a > steer_max) steer_max = a;
        } else if (strcmp(name, "rt/markers/track") == 0) {
          track_markers = ((const visualization_msgs_msg_dds__MarkerArray_*)s)->markers._length;
        } else if (strcmp(name, "rt/perception/object_recognition/tracking/objects") == 0) {
          const long n_objects =
              ((const autoware_auto_perception_msgs_msg_dds__TrackedObjects_*)s)->objects._length;
          if (n_objects > tracked_max) tracked_max = n_objects;
        } else if (strcmp(name, "rt/perception/object_recognition/objects") == 0) {
          const autoware_auto_perception_msgs_msg_dds__PredictedObjects_* p = s;
          for (uint32_t o = 0; o < p->objects._length; ++o) {
            const long poses =
                p->objects._buffer[o].kinematics.predicted_paths._length > 0
                    ? (long)p->objects._buffer[o].kinematics.predicted_paths._buffer[0].path._length
                    : 0;
            if (poses > predicted_path_max) predicted_path_max = poses;
          }
        } else if (strcmp(name, "rt/planning/lane_decision") == 0) {
          snprintf(decision_selected, sizeof decision_selected, "%s",
                   ((const slipstream_msgs_msg_dds__LaneDecision_*)s)->selected_lane);
        } else if (strcmp(name, "rt/race/score") == 0) {
          const slipstream_msgs_msg_dds__RaceScore_* r = s;
          score_time = r->time;
          score_finished = r->has_finished;
          score_contacts = r->contacts;
          score_npcs = r->npcs;
          score_at = dds_time();
        }
      }
      dds_return_loan(topics[i].reader, samples, k);
    }
    if (!got) dds_sleepfor(DDS_USECS(500));
  }

  printf("{\"counts\": {");
  for (int i = 0; i < n; ++i) {
    printf("%s\"%s\": %ld", i ? ", " : "", topics[i].name + 2, topics[i].count);
  }
  printf("},\n \"clock\": {\"last\": %.6f, \"backwards\": %.6f},\n", clock_last, clock_backwards);
  printf(" \"points\": {\"width\": %ld, \"pointStep\": %ld, \"data\": %ld, \"fields\": \"%s\"},\n",
         cloud_width, cloud_point_step, cloud_data, cloud_fields);
  printf(
      " \"odometry\": {\"t\": %.6f, \"x\": %.6f, \"y\": %.6f, \"qz\": %.6f, \"qw\": %.6f, "
      "\"frame\": \"%s\", \"child\": \"%s\"},\n",
      odom_t, odom_x, odom_y, odom_qz, odom_qw, odom_frame, odom_child);
  printf(" \"tf\": %ld, \"trajectoryPoints\": %ld, \"steeringMax\": %.6f, \"trackMarkers\": %ld,\n",
         tf_transforms, traj_points, steer_max, track_markers);
  printf(" \"decision\": \"%s\", \"trackedMax\": %ld, \"predictedPathMax\": %ld,\n",
         decision_selected, tracked_max, predicted_path_max);
  printf(" \"score\": {\"time\": %.6f, \"finished\": %d, \"contacts\": %d, \"npcs\": %d}}\n",
         score_time, score_finished, score_contacts, score_npcs);
  dds_delete(participant);
  return score_time >= 0.0 ? 0 : 1;
}
