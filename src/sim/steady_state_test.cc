#include "sim/steady_state.h"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/angles.h"
#include "raceline/speed_profile.h"
#include "sim/vehicle_model.h"

namespace slipstream {
namespace {

constexpr double kG = 9.81;

// The acceleration command that makes the model's drive or brakes give the solved force.
// (The model's request adds the drag at the body's forward speed.)
double AccelerationCommandOf(const SteadyState& s, const VehicleParams& p) {
  const double drag = 0.5 * p.air_density * p.drag_area * s.vx * s.vx;
  const double rolling = p.rolling_resistance * (s.front_normal + s.rear_normal);
  double total = s.front_longitudinal + s.rear_longitudinal;
  if (total < 0.0) total = s.front_longitudinal / p.brake_front_share;  // the brakes' request
  return (total - drag - rolling) / p.mass;
}

VehicleState StateOf(const SteadyState& s) {
  VehicleState x;
  x.vx = s.vx;
  x.vy = s.vy;
  x.yaw_rate = s.yaw_rate;
  x.steering = s.steering;
  return x;
}

TEST(SteadyState, IsAnEquilibriumOfTheModel) {
  // The solved state, fed to the simulator's model with the solved commands, does not move: every
  // body acceleration balances (a straight, a turn, a banked turn, a turn while braking).
  const VehicleParams p;
  struct Case {
    SteadyStateQuery query;
  };
  for (const SteadyStateQuery& q :
       {SteadyStateQuery{.speed = 40.0}, SteadyStateQuery{.speed = 40.0, .lateral = 4.0},
        SteadyStateQuery{.speed = 45.0, .lateral = 6.0, .bank = 0.16},
        SteadyStateQuery{.speed = 30.0, .lateral = 3.0, .longitudinal = 1.0},
        SteadyStateQuery{.speed = 30.0, .lateral = 3.0, .longitudinal = -3.0}}) {
    SCOPED_TRACE(testing::Message() << "v " << q.speed << " a_y " << q.lateral << " a_x "
                                    << q.longitudinal << " bank " << q.bank);
    const SteadyState s = SolveSteadyState(p, q);
    ASSERT_TRUE(s.Feasible());
    const VehicleInput input{.steering_command = s.steering,
                             .acceleration_command = AccelerationCommandOf(s, p)};
    VehicleForces forces;
    const VehicleState d = Derivative(StateOf(s), input, p, MakeRoadAngles(-q.bank, 0.0), &forces);
    const double v = std::hypot(s.vx, s.vy);
    EXPECT_NEAR(v, q.speed, 1e-9);
    // Constant side slip angle while the speed changes: v̇_x = a vx / v, v̇_y = a vy / v.
    EXPECT_NEAR(d.vx, q.longitudinal * s.vx / v, 1e-6);
    EXPECT_NEAR(d.vy, q.longitudinal * s.vy / v, 1e-6);
    EXPECT_NEAR(d.yaw_rate, 0.0, 1e-6);
    EXPECT_NEAR(s.vx * s.yaw_rate, q.lateral * s.vx / v, 1e-9);
    EXPECT_NEAR(forces.front_lateral, s.front_lateral, 1e-6);
    EXPECT_NEAR(forces.rear_lateral, s.rear_lateral, 1e-6);
  }
}

TEST(SteadyState, FrontLimitedCarHoldsMuGTimesCosSteering) {
  // No drag, no rolling resistance and all the downforce on the rear: the front axle saturates
  // first, where its body-lateral force F_y,f cos δ = m a_y l_r / L reaches μ F_z,f cos δ with
  // F_z,f = m g l_r / L. The body's lateral acceleration is the centripetal one's component
  // a cos β (the rear supplies the rest, along the body), so a cos β = μ g cos δ.
  VehicleParams p;
  p.drag_area = 0.0;
  p.rolling_resistance = 0.0;
  p.downforce_front = 0.0;
  const double a = MaxSteadyLateral(p, 30.0, 0.0);
  const SteadyState s = SolveSteadyState(p, {.speed = 30.0, .lateral = a});
  ASSERT_TRUE(s.Feasible());
  // (At the peak the slip angle is ill-conditioned in the force: the steering the fixed point
  // stops at is good to ~1e-4 rad, hence 1e-3 m/s² rather than the bisection's 1e-6.)
  EXPECT_NEAR(a * s.vx / 30.0, p.friction * kG * std::cos(s.steering), 1e-3);
  EXPECT_GT(a * s.vx / 30.0, 0.97 * p.friction * kG);
  EXPECT_EQ(SolveSteadyState(p, {.speed = 30.0, .lateral = a + 1e-4}).limit,
            SteadyStateLimit::kFrontGrip);
}

TEST(SteadyState, BankingRaisesTheLimitAsTheNormalLoadAndGravityDo) {
  // A banked turn: the tires carry a cos b − g sin b laterally, pressed by g cos b + a sin b.
  // Without aero and with both axles alike that is the point mass's a = g (μ + tan b)/(1 − μ tan b)
  // less what the rear's traction needs for the side slip.
  VehicleParams p;
  p.drag_area = 0.0;
  p.rolling_resistance = 0.0;
  p.downforce_front = 0.0;
  p.downforce_rear = 0.0;
  const double bank = 0.16;
  const double point_mass =
      kG * (p.friction + std::tan(bank)) / (1.0 - p.friction * std::tan(bank));
  const double flat = MaxSteadyLateral(p, 30.0, 0.0);
  const double banked = MaxSteadyLateral(p, 30.0, bank);
  EXPECT_LT(flat, p.friction * kG);
  EXPECT_GT(flat, 0.97 * p.friction * kG);
  EXPECT_LT(banked, point_mass);
  EXPECT_GT(banked, 0.97 * point_mass);
}

TEST(SteadyState, LongitudinalRangeShrinksToNothingAtTheLateralLimit) {
  const VehicleParams p;
  const double a_max = MaxSteadyLateral(p, 40.0, 0.0);
  const LongitudinalRange straight = SteadyLongitudinalRange(p, 40.0, 0.0, 0.0);
  const LongitudinalRange half = SteadyLongitudinalRange(p, 40.0, 0.0, 0.5 * a_max);
  const LongitudinalRange limit = SteadyLongitudinalRange(p, 40.0, 0.0, a_max);
  EXPECT_GT(straight.max, half.max);
  EXPECT_LT(straight.min, half.min);
  EXPECT_GT(half.max, limit.max);
  EXPECT_NEAR(limit.max, 0.0, 1e-3);  // at the steady limit it can just hold its speed
  // Power-limited on the straight: (P/v − drag − rolling) / m.
  const double aero = 0.5 * p.air_density * 40.0 * 40.0;
  const double load = p.mass * kG + aero * (p.downforce_front + p.downforce_rear);
  const double power_limited =
      (p.max_power / 40.0 - aero * p.drag_area - p.rolling_resistance * load) / p.mass;
  const LongitudinalRange tires = SteadyLongitudinalRange(p, 40.0, 0.0, 0.0, false);
  EXPECT_NEAR(straight.max, std::min(power_limited, tires.max), 1e-5);
  // Braking on the straight: the front brakes' share saturates the front tires first.
  EXPECT_LT(straight.min, -5.0);
  EXPECT_EQ(SolveSteadyState(p, {.speed = 40.0, .longitudinal = straight.min - 1e-3}).limit,
            SteadyStateLimit::kFrontBrake);
}

// Drives the simulator's model round a circle of radius v²/a at speed v: the solved steady state
// as feedforward, a little feedback on the distance from the circle, the course and the speed.
// Returns whether the car held the circle (within 0.5 m) and the speed (within 0.3 m/s) over the
// last 10 of 30 s.
bool HoldsCircle(const VehicleParams& p, double speed, double lateral, double bank,
                 const SteadyState& feedforward) {
  const double radius = speed * speed / lateral;
  VehicleState x = StateOf(feedforward);
  x.x = radius;
  x.y = 0.0;
  x.yaw = kPi / 2.0 - std::atan2(x.vy, x.vx);
  const double accel_ff = AccelerationCommandOf(feedforward, p);
  const RoadAngles road = MakeRoadAngles(-bank, 0.0);
  constexpr double kDt = 0.005;
  bool held = true;
  for (int i = 0; i < 6000; ++i) {
    const double distance = std::hypot(x.x, x.y);
    const double course = x.yaw + std::atan2(x.vy, x.vx);
    const double tangent = std::atan2(x.y, x.x) + kPi / 2.0;
    const double course_error = WrapAngle(course - tangent);
    const double v = std::hypot(x.vx, x.vy);
    const VehicleInput input{
        .steering_command = feedforward.steering + 0.01 * (distance - radius) - 0.3 * course_error,
        .acceleration_command = accel_ff + 1.0 * (speed - v)};
    x = StepRk4(x, input, p, road, kDt);
    if (i * kDt >= 20.0 && (std::abs(distance - radius) > 0.5 || std::abs(v - speed) > 0.3)) {
      held = false;
    }
  }
  return held;
}

TEST(SteadyState, SimulatedCarHoldsNinetyFivePercentOfTheEnvelopeAndNotOneHundredFive) {
  const VehicleParams p;
  for (const auto& [speed, bank] :
       {std::pair{40.0, 0.0}, std::pair{45.0, 0.16}, std::pair{25.0, 0.0}}) {
    SCOPED_TRACE(testing::Message() << "v " << speed << " bank " << bank);
    const double a_max = MaxSteadyLateral(p, speed, bank);
    const SteadyState at95 =
        SolveSteadyState(p, {.speed = speed, .lateral = 0.95 * a_max, .bank = bank});
    ASSERT_TRUE(at95.Feasible());
    EXPECT_TRUE(HoldsCircle(p, speed, 0.95 * a_max, bank, at95));
    // Beyond the envelope there is no steady state to start from: start from the limit's.
    const SteadyState at100 = SolveSteadyState(p, {.speed = speed, .lateral = a_max, .bank = bank});
    EXPECT_FALSE(HoldsCircle(p, speed, 1.05 * a_max, bank, at100));
  }
}

TEST(SteadyState, EnvelopeSamplesTheSteadyStatesAndTheProfileDrivesOnIt) {
  const VehicleParams p;
  const GgvEnvelope e = ComputeGgvEnvelope(p);
  ASSERT_EQ(Validate(e), "");
  EXPECT_EQ(e.speeds.back(), p.max_speed);
  // At a grid point: the steady state's own numbers.
  EXPECT_DOUBLE_EQ(e.LateralMax(40.0, 0.15), MaxSteadyLateral(p, 40.0, 0.15));
  const LongitudinalRange half =
      SteadyLongitudinalRange(p, 40.0, 0.0, 0.5 * e.LateralMax(40.0, 0.0));
  EXPECT_NEAR(e.Longitudinal(40.0, 0.0, 0.5).max, half.max, 1e-12);
  EXPECT_NEAR(e.Longitudinal(40.0, 0.0, 0.5).min, half.min, 1e-12);
  // A speed profile on it: a turn's speed limit is where v²/R meets the envelope, and the car
  // holds it (the steady state at that speed exists, 1 % faster it does not).
  SpeedProfileParams profile;
  profile.envelope = std::make_shared<const GgvEnvelope>(e);
  for (double radius : {150.0, 300.0}) {
    SCOPED_TRACE(testing::Message() << "R " << radius);
    // A left turn banked 0.15 rad toward its inside (TUM's sign: < 0).
    const LinePoint turn{1.0, 1.0 / radius, -0.15, 0.0};
    const double v = LateralSpeedLimit(turn, profile);
    ASSERT_GT(v, 20.0);
    EXPECT_TRUE(SolveSteadyState(p, {.speed = v, .lateral = 0.999 * v * v / radius, .bank = 0.15})
                    .Feasible());
    const double faster = 1.01 * v;
    EXPECT_FALSE(
        SolveSteadyState(p, {.speed = faster, .lateral = faster * faster / radius, .bank = 0.15})
            .Feasible());
  }
}

}  // namespace
}  // namespace slipstream
