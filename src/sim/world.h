#pragma once

#include <deque>
#include <vector>

#include "msgs/control_command.h"
#include "sim/collision.h"
#include "sim/npc.h"
#include "sim/scenario.h"
#include "sim/vehicle_model.h"
#include "track/track.h"

namespace slipstream {

/// The road's roll and pitch under a car at track arc length s heading `yaw`: the track's banking
/// and grade turned by the car's heading error.
RoadAngles RoadUnder(const Track& track, double s, double yaw);

/// One contact episode's start: which cars (index 0 is the ego, i > 0 is NPC i - 1).
struct ContactEvent {
  double t = 0.0;
  int first = 0;
  int second = 0;
  Vec2 point;
};

/// The simulated world: the ego on the vehicle model, NPCs on their paths, contacts between all
/// footprints. Contacts are counted once per episode: from the first touch until the boxes are
/// 0.5 m apart on every side.
/// Response: NPCs are kinematic (infinitely heavy, as LGSVL's waypoint NPCs were), so the ego is
/// pushed out along the contact normal and loses its approaching normal velocity (restitution 0.2);
/// NPC pairs get no response. An NPC whose own front made the contact stops for good.
/// On a circuit that crosses itself (Track::crossings()) the crossing is a bridge: cars at it on
/// different passes are on different levels and do not touch.
class World {
 public:
  World(const Track& track, const Scenario& scenario);

  /// The command the ego's actuators receive; the steering part takes effect after the car's
  /// steering delay.
  void SetCommand(const msgs::ControlCommand& command);
  /// Advances everything by dt; returns the contact episodes that began in this step.
  std::vector<ContactEvent> Step(double dt);

  double Time() const { return t_; }
  const VehicleState& Ego() const { return ego_; }
  const VehicleParams& EgoParams() const { return params_; }
  /// base_link (rear axle centre) of the ego in the map frame.
  Vec2 EgoBaseLink() const;
  double EgoSpeed() const { return std::hypot(ego_.vx, ego_.vy); }
  /// Frenet coordinates of the ego's base_link, updated every step.
  const FrenetPoint& EgoFrenet() const { return ego_frenet_; }
  double EgoTrackS() const { return ego_frenet_.s; }
  OrientedBox EgoBox() const;
  std::size_t NumNpcs() const { return npcs_.size(); }
  const NpcState& NpcStateAt(std::size_t i) const { return npc_states_[i]; }
  const NpcPose& NpcPoseOf(std::size_t i) const { return npc_states_[i].pose; }
  OrientedBox NpcBox(std::size_t i) const;
  /// Centerline s of NPC i: on a track that crosses itself, followed step by step from its start
  /// (a global projection at the crossing could pick the other pass); elsewhere the global
  /// projection of its position.
  double NpcTrackS(std::size_t i) const;
  /// The road under the ego, in its frame (banking and grade turned by its heading error).
  RoadAngles EgoRoad() const;

 private:
  const Track* track_;
  VehicleParams params_;
  VehicleState ego_;
  FrenetPoint ego_frenet_;
  double t_ = 0.0;
  std::deque<msgs::ControlCommand> pending_;  // steering commands waiting out the delay
  VehicleInput input_;
  std::vector<Npc> npcs_;
  std::vector<NpcState> npc_states_;
  std::vector<double> npc_track_s_;          // followed only on a track with crossings
  std::vector<std::vector<bool>> touching_;  // [i][j], i < j, over all cars
};

}  // namespace slipstream
