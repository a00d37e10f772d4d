#include "control/mpc.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

namespace slipstream {
namespace {

// A path of `n` points 1 m apart with curvature `kappa` from (0, 0) heading +x, at `speed`.
msgs::Trajectory Arc(double kappa, double speed, int n = 200, double y0 = 0.0) {
  msgs::Trajectory t;
  t.spacing = 1.0;
  double x = 0.0, y = y0, yaw = 0.0;
  for (int i = 0; i < n; ++i) {
    t.points.push_back({x, y, yaw, kappa, speed, 0.0});
    x += std::cos(yaw + 0.5 * kappa);
    y += std::sin(yaw + 0.5 * kappa);
    yaw += kappa;
  }
  return t;
}

msgs::Odometry At(double x, double y, double yaw, double speed) {
  msgs::Odometry o;
  o.x = x;
  o.y = y;
  o.yaw = yaw;
  o.linear_x = speed;
  return o;
}

TEST(MpcTest, OnTheReferenceItCommandsTheFeedforward) {
  MpcParams params;
  MpcController mpc(params);
  const double kappa = 1.0 / 250.0;
  const MpcResult r = mpc.Control(At(0, 0, 0, 40.0), Arc(kappa, 40.0), std::atan(2.9718 * kappa));
  ASSERT_EQ(r.status, MpcStatus::kOk) << r.message;
  EXPECT_NEAR(r.command.steering_angle, std::atan(2.9718 * kappa), 2e-3);
  EXPECT_NEAR(r.command.acceleration, 0.0, 0.05);
}

// An envelope whose steady steering is 0.1 rad at its 20 m/s² limit at every speed, linear in the
// lateral acceleration between: twice the kinematic model's on the arcs below.
GgvEnvelope SteeringEnvelope() {
  GgvEnvelope e;
  e.speeds = {0.0, 80.0};
  e.banks = {0.0};
  e.lateral_ratios = {0.0, 1.0};
  e.lateral_max = {20.0, 20.0};
  e.accel_max = {6.0, 6.0, 6.0, 6.0};
  e.accel_min = {-9.0, -9.0, -9.0, -9.0};
  e.steering = {0.0, 0.1, 0.0, 0.1};
  return e;
}

TEST(MpcTest, TheEnvelopeFeedforwardCommandsTheCarsSteadySteeringAndTheQpKeepsIt) {
  const double kappa = 1.0 / 250.0, v = 40.0;  // 6.4 m/s²: the envelope's 0.032 rad
  const double kinematic = std::atan(2.9718 * kappa);
  const double car = 0.1 * v * v * kappa / 20.0;
  ASSERT_GT(car, 1.5 * kinematic);
  MpcParams params;
  params.understeer_adaptation = 0.0;
  params.use_grip_limits = false;
  params.limits.envelope = std::make_shared<const GgvEnvelope>(SteeringEnvelope());
  ASSERT_EQ(Validate(params), "");
  MpcController model(params);
  params.steering_feedforward = SteeringFeedforward::kEnvelope;
  ASSERT_EQ(Validate(params), "");
  MpcController envelope(params);
  const MpcResult a = model.Control(At(0, 0, 0, v), Arc(kappa, v), kinematic);
  const MpcResult b = envelope.Control(At(0, 0, 0, v), Arc(kappa, v), car);
  ASSERT_EQ(a.status, MpcStatus::kOk) << a.message;
  ASSERT_EQ(b.status, MpcStatus::kOk) << b.message;
  EXPECT_NEAR(a.command.steering_angle, kinematic, 2e-3);
  // On the reference the model, linearized at its own steering, predicts no error to correct:
  // the command is the car's steady steering, not pulled back toward the model's.
  EXPECT_NEAR(b.command.steering_angle, car, 2e-3);
  // Without a steering table it is a configuration error naming the field.
  params.limits.envelope = nullptr;
  EXPECT_NE(Validate(params).find("steering_feedforward"), std::string::npos);
}

TEST(MpcTest, PredictionStaysOnTheReferenceWhenStartingOnIt) {
  MpcController mpc(MpcParams{});
  const double kappa = 1.0 / 250.0;
  EXPECT_TRUE(mpc.Predicted().empty());  // nothing solved yet
  ASSERT_EQ(mpc.Control(At(0, 0, 0, 40.0), Arc(kappa, 40.0), std::atan(2.9718 * kappa)).status,
            MpcStatus::kOk);
  const std::vector<BicycleState> predicted = mpc.Predicted();
  ASSERT_EQ(predicted.size(), 30u);
  ASSERT_EQ(mpc.reference().size(), 31u);
  for (std::size_t k = 0; k < predicted.size(); ++k) {
    const BicycleState& r = mpc.reference()[k + 1];
    EXPECT_NEAR(predicted[k].x, r.x, 0.05) << k;
    EXPECT_NEAR(predicted[k].y, r.y, 0.05) << k;
    EXPECT_NEAR(predicted[k].speed, r.speed, 0.05) << k;
  }
  // 3 s at 40 m/s: 120 m along the arc, a chord of 2 R sin(120 / 2R).
  EXPECT_NEAR(std::hypot(predicted.back().x, predicted.back().y), 500.0 * std::sin(120.0 / 500.0),
              0.5);
}

TEST(MpcTest, SteersBackTowardTheLineAndSpeedsUpTowardTheReference) {
  MpcController mpc(MpcParams{});
  // 1 m right of a straight line heading +x, slower than planned.
  const MpcResult r = mpc.Control(At(0, -1.0, 0, 35.0), Arc(0.0, 40.0), 0.0);
  ASSERT_EQ(r.status, MpcStatus::kOk) << r.message;
  EXPECT_GT(r.command.steering_angle, 0.0);
  EXPECT_GT(r.command.acceleration, 0.5);
}

TEST(MpcTest, UnconstrainedSolutionEqualsTheExplicitInverseFormulation) {
  MpcParams params;
  params.solver = MpcSolver::kUnconstrained;
  MpcController mpc(params);
  const MpcResult r = mpc.Control(At(2.0, -0.8, 0.05, 30.0), Arc(1.0 / 120.0, 42.0), 0.01);
  ASSERT_EQ(r.status, MpcStatus::kOk);
  const SparseQp& qp = mpc.last_qp();
  const Eigen::VectorXd u_cholesky = -qp.hessian.llt().solve(qp.linear);
  const Eigen::VectorXd u_inverse = mpc.ReferenceExplicitInverse();
  ASSERT_EQ(u_inverse.size(), 2 * params.horizon);
  EXPECT_LT((u_cholesky - u_inverse).lpNorm<Eigen::Infinity>(),
            1e-6 * (1.0 + u_cholesky.lpNorm<Eigen::Infinity>()));
}

TEST(MpcTest, DynamicModelUnconstrainedSolutionEqualsTheExplicitInverseFormulation) {
  MpcParams params;
  params.solver = MpcSolver::kUnconstrained;
  params.vehicle_model = MpcModel::kDynamic;
  MpcController mpc(params);
  msgs::Odometry ego = At(2.0, -0.8, 0.05, 30.0);
  ego.linear_y = -0.3;
  ego.angular_z = 0.2;
  ASSERT_EQ(mpc.Control(ego, Arc(1.0 / 120.0, 42.0), 0.01).status, MpcStatus::kOk);
  const SparseQp& qp = mpc.last_qp();
  const Eigen::VectorXd u_cholesky = -qp.hessian.llt().solve(qp.linear);
  const Eigen::VectorXd u_inverse = mpc.ReferenceExplicitInverse();
  EXPECT_LT((u_cholesky - u_inverse).lpNorm<Eigen::Infinity>(),
            1e-6 * (1.0 + u_cholesky.lpNorm<Eigen::Infinity>()));
  // Its own predicted states: the pose part of a six-state prediction.
  EXPECT_EQ(mpc.Predicted().size(), static_cast<std::size_t>(params.horizon));
}

TEST(MpcTest, DynamicModelBelowItsMinimumSpeedIsTheKinematicOne) {
  MpcParams kinematic;
  MpcParams dynamic = kinematic;
  dynamic.vehicle_model = MpcModel::kDynamic;
  MpcController a(kinematic), b(dynamic);
  const msgs::Odometry slow = At(0.0, -0.5, 0.02, 0.5 * dynamic.dynamic.min_speed);
  const MpcResult ra = a.Control(slow, Arc(1.0 / 150.0, 40.0), 0.0);
  const MpcResult rb = b.Control(slow, Arc(1.0 / 150.0, 40.0), 0.0);
  EXPECT_EQ(ra.command.acceleration, rb.command.acceleration);
  EXPECT_EQ(ra.command.steering_angle, rb.command.steering_angle);
}

TEST(MpcTest, DynamicModelClosedLoopHoldsAnArcOnItsModel) {
  // The dynamic MPC driving its own model (RK4 at 200 Hz, commands at 50 Hz) from 2 m off a 200 m
  // arc: it settles on the arc with the model's side slip and yaw rate.
  MpcParams params;
  params.use_grip_limits = false;
  params.vehicle_model = MpcModel::kDynamic;
  MpcController mpc(params);
  const double radius = 200.0, kappa = 1.0 / radius;
  msgs::Trajectory circle;
  circle.spacing = 1.0;
  DynamicVector s;
  s << 0.0, -2.0, 0.0, 35.0, 0.0, 0.0;
  BicycleInput u{0.0, 0.0};
  const double h = 0.005;
  for (int step = 0; step < 2000; ++step) {
    if (step % 4 == 0) {
      const double angle = std::atan2(s[0], radius - s[1]);
      circle.points.clear();
      for (int i = 0; i < 180; ++i) {
        const double a = angle + i / radius;
        circle.points.push_back(
            {radius * std::sin(a), radius - radius * std::cos(a), a, kappa, 40.0, 0.0});
      }
      msgs::Odometry odometry = At(s[0], s[1], s[2], s[3]);
      odometry.linear_y = s[4];
      odometry.angular_z = s[5];
      odometry.stamp = h * step;
      const MpcResult r = mpc.Control(odometry, circle, u.steering);
      ASSERT_NE(r.status, MpcStatus::kBadReference) << r.message;
      u = {r.command.acceleration, r.command.steering_angle};
    }
    const DynamicVector k1 = DynamicDerivative(s, u, params.dynamic);
    const DynamicVector k2 = DynamicDerivative(s + 0.5 * h * k1, u, params.dynamic);
    const DynamicVector k3 = DynamicDerivative(s + 0.5 * h * k2, u, params.dynamic);
    const DynamicVector k4 = DynamicDerivative(s + h * k3, u, params.dynamic);
    s += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  EXPECT_LT(std::abs(std::hypot(s[0], s[1] - radius) - radius), 0.1);
  EXPECT_NEAR(s[3], 40.0, 0.5);
  EXPECT_NEAR(s[5], s[3] * kappa, 0.01);
}

TEST(MpcTest, ConstrainedSolutionRespectsEveryLimit) {
  MpcParams params;
  MpcController mpc(params);
  // Far off a tight arc: the unconstrained answer would steer beyond the limits.
  const MpcResult r = mpc.Control(At(0, -6.0, -0.2, 40.0), Arc(1.0 / 60.0, 40.0), 0.0);
  ASSERT_NE(r.status, MpcStatus::kBadReference);
  const SparseQp& qp = mpc.last_qp();
  MpcParams free_params = params;
  free_params.solver = MpcSolver::kUnconstrained;
  MpcController free(free_params);
  free.Control(At(0, -6.0, -0.2, 40.0), Arc(1.0 / 60.0, 40.0), 0.0);
  const Eigen::VectorXd u_free = -free.last_qp().hessian.llt().solve(free.last_qp().linear);
  const Eigen::VectorXd rows_free = qp.constraints * u_free;
  bool free_violates = false;
  for (Eigen::Index i = 0; i < rows_free.size(); ++i) {
    free_violates =
        free_violates || rows_free[i] > qp.upper[i] + 1e-6 || rows_free[i] < qp.lower[i] - 1e-6;
  }
  EXPECT_TRUE(free_violates) << "the test case should need the constraints";
  const double rate = params.max_steering_rate * params.dt;
  EXPECT_LE(std::abs(r.command.steering_angle), rate + 1e-9);
  EXPECT_LE(std::abs(r.command.steering_angle), params.max_steering + 1e-9);
  EXPECT_LE(r.command.acceleration, params.max_acceleration + 1e-9);
  EXPECT_GE(r.command.acceleration, params.min_acceleration - 1e-9);
}

TEST(MpcTest, ClosedLoopOnTheModelConvergesToAnArc) {
  // The MPC driving its own model (Euler at 100 Hz, commands at 50 Hz) from 2 m off a 200 m arc.
  // A kinematic car has no grip limit: off with the grip bounds.
  MpcParams params;
  params.use_grip_limits = false;
  MpcController mpc(params);
  const double radius = 200.0, kappa = 1.0 / radius;
  // A full circle of reference around (0, radius).
  msgs::Trajectory circle;
  circle.spacing = 1.0;
  const int n = static_cast<int>(2.0 * std::numbers::pi * radius);
  BicycleState s{0.0, -2.0, 0.0, 35.0};
  BicycleInput u{0.0, 0.0};
  double lateral_error = 0.0;
  for (int step = 0; step < 1000; ++step) {
    if (step % 2 == 0) {
      // The trajectory from the ego's foot point on the circle.
      const double angle = std::atan2(s.x, radius - s.y);
      circle.points.clear();
      for (int i = 0; i < 180; ++i) {
        const double a = angle + i / radius;
        circle.points.push_back(
            {radius * std::sin(a), radius - radius * std::cos(a), a, kappa, 40.0, 0.0});
      }
      msgs::Odometry odometry = At(s.x, s.y, s.yaw, s.speed);
      odometry.stamp = 0.01 * step;  // the warm start moves on by the time since the last call
      const MpcResult r = mpc.Control(odometry, circle, u.steering);
      ASSERT_NE(r.status, MpcStatus::kBadReference) << r.message;
      u = {r.command.acceleration, r.command.steering_angle};
    }
    const BicycleState d = Derivative(s, u, params.model);
    s = {s.x + 0.01 * d.x, s.y + 0.01 * d.y, s.yaw + 0.01 * d.yaw, s.speed + 0.01 * d.speed};
    lateral_error = std::hypot(s.x, s.y - radius) - radius;
  }
  (void)n;
  EXPECT_LT(std::abs(lateral_error), 0.1);
  EXPECT_NEAR(s.speed, 40.0, 0.5);
}

TEST(MpcTest, ResetStartsOverAsAFreshController) {
  MpcController used(MpcParams{});
  used.Control(At(0, -3.0, 0.1, 30.0), Arc(1.0 / 150.0, 45.0), 0.02);
  used.Control(At(1.0, -2.5, 0.08, 31.0), Arc(1.0 / 150.0, 45.0), 0.02);
  used.Reset();
  MpcController fresh(MpcParams{});
  const msgs::Odometry ego = At(0.5, -1.5, -0.05, 40.0);
  const MpcResult a = used.Control(ego, Arc(1.0 / 250.0, 42.0), 0.01);
  const MpcResult b = fresh.Control(ego, Arc(1.0 / 250.0, 42.0), 0.01);
  EXPECT_EQ(a.qp_iterations, b.qp_iterations);
  EXPECT_EQ(a.command.acceleration, b.command.acceleration);
  EXPECT_EQ(a.command.steering_angle, b.command.steering_angle);
}

TEST(MpcTest, GripLimitsStopAccelerationInACornerAtTheLimit) {
  // The AV-21 (μ = 0.5) at 36 m/s on a flat 200 m arc is past what its tires give laterally:
  // no acceleration is allowed, however slow against the reference.
  MpcParams params;
  MpcController mpc(params);
  const MpcResult r =
      mpc.Control(At(0, 0, 0, 36.0), Arc(1.0 / 200.0, 45.0), std::atan(2.9718 / 200));
  EXPECT_LE(r.command.acceleration, 1e-9);
  params.use_grip_limits = false;
  MpcController free(params);
  EXPECT_GT(free.Control(At(0, 0, 0, 36.0), Arc(1.0 / 200.0, 45.0), 0.0148).command.acceleration,
            1.0);
}

TEST(MpcTest, PaperWeightsAreTheBaselineRescaled) {
  const MpcWeights b = BaselineWeights(), p = PaperWeights();
  EXPECT_DOUBLE_EQ(p.lateral, 0.75 * b.lateral);
  EXPECT_DOUBLE_EQ(p.heading, 0.75 * b.heading);
  EXPECT_DOUBLE_EQ(p.speed, 20.0 * b.speed);
  EXPECT_DOUBLE_EQ(p.steering_rate, b.steering_rate);
}

TEST(MpcTest, RejectsBadParametersByName) {
  MpcParams p;
  p.horizon = 1;
  EXPECT_EQ(Validate(p), "horizon: must be 2..200 steps");
  p = {};
  p.weights.steering = 0.0;
  EXPECT_EQ(Validate(p), "weights.steering: must be > 0");
  p = {};
  p.weights.lateral = -1.0;
  EXPECT_EQ(Validate(p), "weights.lateral: must be a number >= 0");
  p = {};
  p.qp.alpha = 2.5;
  EXPECT_EQ(Validate(p), "qp.alpha: must be in (0, 2)");
  p = {};
  p.max_understeer = 1.0;
  EXPECT_EQ(Validate(p), "max_understeer: must be in [0, 0.1] rad/(m/s²)");
  p = {};
  p.dynamic.yaw_inertia = 0.0;
  EXPECT_EQ(Validate(p), "dynamic.yaw_inertia: must be > 0");
  MpcController mpc(MpcParams{});
  EXPECT_EQ(mpc.Control(At(0, 0, 0, 10), msgs::Trajectory{}, 0.0).status, MpcStatus::kBadReference);
}

}  // namespace
}  // namespace slipstream
