#include "sim/world.h"

#include <cmath>

#include "geometry/angles.h"

namespace slipstream {
namespace {

// Gap (m, on every side) the boxes must open before a contact episode ends.
constexpr double kEpisodeGap = 0.5;

}  // namespace

World::World(const Track& track, const Scenario& scenario)
    : track_(&track), params_(scenario.vehicle), npcs_(scenario.npcs) {
  const Vec2 forward = UnitFromAngle(scenario.ego.yaw);
  const Vec2 cg = scenario.ego.position + forward * params_.cg_to_rear_axle;
  ego_.x = cg.x;
  ego_.y = cg.y;
  ego_.yaw = scenario.ego.yaw;
  ego_.vx = scenario.ego.speed;
  ego_frenet_ = track.ToFrenet(scenario.ego.position);
  for (const Npc& npc : npcs_) npc_states_.push_back(slipstream::NpcStateAt(npc.path, npc.start_s));
  if (!track.crossings().empty()) {
    for (const NpcState& npc : npc_states_) {
      npc_track_s_.push_back(track.ToFrenet(npc.pose.position).s);
    }
  }
  const std::size_t cars = npcs_.size() + 1;
  touching_.assign(cars, std::vector<bool>(cars, false));
}

void World::SetCommand(const msgs::ControlCommand& command) {
  input_.acceleration_command = command.acceleration;
  pending_.push_back(command);
}

Vec2 World::EgoBaseLink() const {
  return Vec2{ego_.x, ego_.y} - UnitFromAngle(ego_.yaw) * params_.cg_to_rear_axle;
}

OrientedBox World::EgoBox() const {
  return {{ego_.x, ego_.y}, ego_.yaw, 0.5 * params_.length, 0.5 * params_.width};
}

double World::NpcTrackS(std::size_t i) const {
  return npc_track_s_.empty() ? track_->ToFrenet(NpcPoseOf(i).position).s : npc_track_s_[i];
}

OrientedBox World::NpcBox(std::size_t i) const {
  const NpcPose pose = NpcPoseOf(i);
  return {pose.position, pose.yaw, 0.5 * npcs_[i].length, 0.5 * npcs_[i].width};
}

RoadAngles RoadUnder(const Track& track, double s, double yaw) {
  // The surface gradient in the track's frame is (grade, tan banking) along (tangent, left normal);
  // sin e and cos e of the heading error come straight from the vectors.
  const double tan_grade = track.Grade(s);
  const double tan_bank = std::tan(track.Banking(s));
  const Vec2 tangent = track.Tangent(s);
  const Vec2 heading = UnitFromAngle(yaw);
  const double sin_e = Cross(tangent, heading);
  const double cos_e = Dot(tangent, heading);
  return MakeRoadAngles(std::atan(-tan_grade * sin_e + tan_bank * cos_e),
                        std::atan(tan_grade * cos_e + tan_bank * sin_e));
}

RoadAngles World::EgoRoad() const { return RoadUnder(*track_, ego_frenet_.s, ego_.yaw); }

std::vector<ContactEvent> World::Step(double dt) {
  // Steering commands reach the wheels after the actuator delay.
  while (!pending_.empty() && pending_.front().stamp <= t_ - params_.steering_delay + 1e-9) {
    input_.steering_command = pending_.front().steering_angle;
    pending_.pop_front();
  }
  ego_ = StepRk4(ego_, input_, params_, EgoRoad(), dt);
  ego_frenet_ = track_->ToFrenet(EgoBaseLink(), ego_frenet_.s);
  for (std::size_t i = 0; i < npcs_.size(); ++i)
    npc_states_[i] = AdvanceNpc(npc_states_[i], npcs_[i].path, dt);
  for (std::size_t i = 0; i < npc_track_s_.size(); ++i) {
    npc_track_s_[i] = track_->ToFrenet(npc_states_[i].pose.position, npc_track_s_[i]).s;
  }
  t_ += dt;
  const auto car_track_s = [&](std::size_t car) {
    return car == 0 ? ego_frenet_.s : npc_track_s_[car - 1];
  };

  std::vector<ContactEvent> events;
  const std::size_t cars = npcs_.size() + 1;
  std::vector<OrientedBox> boxes(cars);
  boxes[0] = EgoBox();
  for (std::size_t i = 0; i < npcs_.size(); ++i) boxes[i + 1] = NpcBox(i);
  for (std::size_t a = 0; a < cars; ++a) {
    for (std::size_t b = a + 1; b < cars; ++b) {
      // Cheap reject before the separating-axis test.
      if (SquaredNorm(boxes[a].center - boxes[b].center) > 36.0 ||
          (!npc_track_s_.empty() && !track_->SamePass(car_track_s(a), car_track_s(b)))) {
        touching_[a][b] = false;
        continue;
      }
      const auto contact = FindBoxContact(boxes[a], boxes[b]);
      if (!contact) {
        // An episode ends only once the cars are apart by a clear gap: cars pushed apart by the
        // response and touching again a moment later are still in the same contact.
        if (touching_[a][b]) {
          OrientedBox grown_a = boxes[a], grown_b = boxes[b];
          grown_a.half_length += kEpisodeGap;
          grown_a.half_width += kEpisodeGap;
          grown_b.half_length += kEpisodeGap;
          grown_b.half_width += kEpisodeGap;
          touching_[a][b] = FindBoxContact(grown_a, grown_b).has_value();
        }
        continue;
      }
      if (!touching_[a][b]) {
        events.push_back({t_, static_cast<int>(a), static_cast<int>(b), contact->point});
        // RULE_EN.md: an NPC whose front made the contact stops on the spot.
        for (const std::size_t car : {a, b}) {
          if (car > 0 && IsFrontContact(boxes[car], contact->point))
            npc_states_[car - 1].stopped = true;
        }
      }
      touching_[a][b] = true;
      if (a == 0) {
        // Push the ego out and remove its approaching normal velocity (world frame).
        const Vec2 n = contact->normal;  // from the ego toward the NPC
        ego_.x -= n.x * contact->depth;
        ego_.y -= n.y * contact->depth;
        const Vec2 forward = UnitFromAngle(ego_.yaw);
        const Vec2 left = LeftNormal(forward);
        const Vec2 v = forward * ego_.vx + left * ego_.vy;
        const NpcPose pose = NpcPoseOf(b - 1);
        const Vec2 u = UnitFromAngle(pose.yaw) * npc_states_[b - 1].speed;
        const double approach = Dot(v - u, n);
        if (approach > 0.0) {
          constexpr double kRestitution = 0.2;
          const Vec2 v_new = v - n * ((1.0 + kRestitution) * approach);
          ego_.vx = std::max(0.0, Dot(v_new, forward));
          ego_.vy = Dot(v_new, left);
        }
      }
    }
  }
  return events;
}

}  // namespace slipstream
