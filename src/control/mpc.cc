#include "control/mpc.h"

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "control/dynamic_bicycle.h"
#include "geometry/angles.h"

namespace slipstream {
namespace {

double Seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// Moves a receding-horizon vector made of `groups` blocks of `count` entries of `width` each on by
// `steps` steps (≥ 0, fractional: linear interpolation between neighbours; the last entry is held).
void ShiftWarmStart(Eigen::VectorXd& v, int groups, int count, int width, double steps) {
  while (steps > 0.0) {
    const double fraction = std::min(steps, 1.0);
    for (int g = 0; g < groups; ++g) {
      const int base = g * count * width;
      for (int k = 0; k + 1 < count; ++k) {
        for (int w = 0; w < width; ++w) {
          double& here = v[base + k * width + w];
          here += fraction * (v[base + (k + 1) * width + w] - here);
        }
      }
    }
    steps -= fraction;
  }
}

}  // namespace

MpcWeights BaselineWeights() { return MpcWeights{}; }

MpcWeights PaperWeights() {
  MpcWeights w = BaselineWeights();
  w.lateral *= 0.75;
  w.longitudinal *= 0.75;
  w.heading *= 0.75;
  w.speed *= 20.0;
  return w;
}

std::string Validate(const MpcParams& p) {
  if (p.horizon < 2 || p.horizon > 200) return "horizon: must be 2..200 steps";
  if (!(p.dt > 0.0 && p.dt <= 1.0)) return "dt: must be in (0, 1] s";
  if (p.steering_feedforward == SteeringFeedforward::kEnvelope &&
      (!p.limits.envelope || p.limits.envelope->steering.empty())) {
    return "steering_feedforward: envelope needs the car's envelope computed from its vehicle file "
           "(planning.lines.speed_model envelope)";
  }
  const MpcWeights& w = p.weights;
  for (const auto& [name, v] :
       {std::pair{"lateral", w.lateral}, std::pair{"longitudinal", w.longitudinal},
        std::pair{"heading", w.heading}, std::pair{"speed", w.speed},
        std::pair{"acceleration", w.acceleration}, std::pair{"steering", w.steering},
        std::pair{"steering_rate", w.steering_rate},
        std::pair{"lateral_velocity", w.lateral_velocity}, std::pair{"yaw_rate", w.yaw_rate}}) {
    if (!(v >= 0.0) || !std::isfinite(v)) {
      return fmt::format("weights.{}: must be a number >= 0", name);
    }
  }
  // The QP must be strictly convex in the inputs.
  if (!(w.acceleration > 0.0)) return "weights.acceleration: must be > 0";
  if (!(w.steering > 0.0)) return "weights.steering: must be > 0";
  if (!(p.model.wheelbase > 0.0)) return "model.wheelbase: must be > 0";
  if (!(p.min_acceleration < 0.0)) return "min_acceleration: must be < 0 m/s²";
  if (!(p.max_acceleration > 0.0)) return "max_acceleration: must be > 0 m/s²";
  if (!(p.max_steering > 0.0)) return "max_steering: must be > 0";
  if (!(p.max_steering_rate > 0.0)) return "max_steering_rate: must be > 0";
  if (!(p.max_speed > 0.0)) return "max_speed: must be > 0";
  if (!(p.lateral_correction_accel >= 0.0)) return "lateral_correction_accel: must be >= 0";
  if (!(p.input_delay >= 0.0 && p.input_delay <= 1.0)) return "input_delay: must be in [0, 1] s";
  if (!(p.understeer_adaptation >= 0.0 && p.understeer_adaptation <= 1.0)) {
    return "understeer_adaptation: must be in [0, 1]";
  }
  if (!(p.max_understeer >= 0.0 && p.max_understeer <= 0.1)) {
    return "max_understeer: must be in [0, 0.1] rad/(m/s²)";
  }
  if (std::string e = Validate(p.qp); !e.empty()) return "qp." + e;
  const DynamicBicycleParams& d = p.dynamic;
  for (const auto& [name, value] :
       {std::pair{"dynamic.mass", d.mass}, std::pair{"dynamic.yaw_inertia", d.yaw_inertia},
        std::pair{"dynamic.cg_to_front_axle", d.cg_to_front_axle},
        std::pair{"dynamic.cg_to_rear_axle", d.cg_to_rear_axle},
        std::pair{"dynamic.front_stiffness_per_load", d.front_stiffness_per_load},
        std::pair{"dynamic.rear_stiffness_per_load", d.rear_stiffness_per_load},
        std::pair{"dynamic.min_speed", d.min_speed}}) {
    if (!(value > 0.0) || !std::isfinite(value)) return std::string(name) + ": must be > 0";
  }
  if (!(d.downforce_front >= 0.0 && d.downforce_rear >= 0.0)) {
    return "dynamic.downforce_front/downforce_rear: must be >= 0";
  }
  return {};
}

MpcController::MpcController(const MpcParams& params) : params_(params), admm_(params.qp) {
  const int n = params_.horizon;
  reference_.resize(static_cast<std::size_t>(n + 1));
  reference_input_.resize(static_cast<std::size_t>(n));
  steering_offset_.assign(static_cast<std::size_t>(n), 0.0);
  envelope_feedforward_ = params_.steering_feedforward == SteeringFeedforward::kEnvelope &&
                          params_.limits.envelope && !params_.limits.envelope->steering.empty();
  accel_low_.resize(static_cast<std::size_t>(n));
  accel_high_.resize(static_cast<std::size_t>(n));
  curvature_.resize(static_cast<std::size_t>(n + 1));
  kinematic_.Resize(n);
  dynamic_.Resize(n);
  qp_.hessian = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  qp_.linear = Eigen::VectorXd::Zero(2 * n);
  qp_.constraints.resize(4 * n, 2 * n);
  qp_.lower = Eigen::VectorXd::Zero(4 * n);
  qp_.upper = Eigen::VectorXd::Zero(4 * n);
}

void MpcController::Reset() {
  x_.resize(0);
  z_.resize(0);
  y_.resize(0);
  understeer_ = 0.0;
  last_acceleration_ = 0.0;
  last_stamp_ = 0.0;
  admm_.ResetPenalty();
}

template <int NX>
void MpcController::Horizon<NX>::Resize(int n) {
  const auto count = static_cast<std::size_t>(n);
  a.resize(count);
  b.resize(count);
  residual.resize(count);
  q.resize(count);
  p.resize(count);
  su = Eigen::MatrixXd::Zero(NX * n, 2 * n);
  free = Eigen::VectorXd::Zero(NX * n);
}

DynamicVector MpcController::DynamicReference(int k) const {
  // The reference's lateral velocity and yaw rate: those of steady cornering on its curvature.
  const BicycleState& r = reference_[static_cast<std::size_t>(k)];
  const DynamicSteadyState ss =
      SteadyCornering(r.speed, curvature_[static_cast<std::size_t>(k)], params_.dynamic);
  DynamicVector x;
  x << r.x, r.y, r.yaw, r.speed, ss.lateral_velocity, ss.yaw_rate;
  return x;
}

bool MpcController::SampleReference(const msgs::Odometry& odom, const msgs::Trajectory& traj) {
  const auto& pts = traj.points;
  if (pts.size() < 2 || !(traj.spacing > 0.0)) return false;
  // The ego's foot point on the trajectory's polyline (it starts at or just behind the ego).
  std::size_t best = 0;
  double best_d2 = INFINITY;
  for (std::size_t i = 0; i < std::min<std::size_t>(pts.size(), 40); ++i) {
    const double d2 =
        (pts[i].x - odom.x) * (pts[i].x - odom.x) + (pts[i].y - odom.y) * (pts[i].y - odom.y);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = i;
    }
  }
  double s = static_cast<double>(best) * traj.spacing;
  if (best + 1 < pts.size()) {
    const double tx = pts[best + 1].x - pts[best].x, ty = pts[best + 1].y - pts[best].y;
    const double along = ((odom.x - pts[best].x) * tx + (odom.y - pts[best].y) * ty) /
                         std::max(tx * tx + ty * ty, 1e-12);
    s += std::clamp(along, -1.0, 1.0) * traj.spacing;
  }
  const double s_end = static_cast<double>(pts.size() - 1) * traj.spacing;
  // Linear interpolation along the polyline; heading unwrapped against the previous sample.
  double banking = 0.0;  // the last sample's
  const auto sample = [&](double at, double yaw_near, BicycleState& out, double& curvature,
                          double& speed) {
    at = std::clamp(at, 0.0, s_end);
    const auto i = std::min(static_cast<std::size_t>(at / traj.spacing), pts.size() - 2);
    const double t = at / traj.spacing - static_cast<double>(i);
    const msgs::TrajectoryPoint& p = pts[i];
    const msgs::TrajectoryPoint& q = pts[i + 1];
    out.x = p.x + t * (q.x - p.x);
    out.y = p.y + t * (q.y - p.y);
    const double yaw = p.yaw + t * WrapAngle(q.yaw - p.yaw);
    out.yaw = yaw_near + WrapAngle(yaw - yaw_near);
    curvature = p.curvature + t * (q.curvature - p.curvature);
    banking = p.banking + t * (q.banking - p.banking);
    speed = p.speed + t * (q.speed - p.speed);
  };
  const int n = params_.horizon;
  const double dt = params_.dt;
  double curvature = 0.0, speed_ref = 0.0;
  sample(s, odom.yaw, reference_[0], curvature, speed_ref);
  curvature_[0] = curvature;
  // The speed reference starts at the ego's speed and follows the trajectory's within the
  // acceleration limits, so the linearization holds from a standing start too.
  double v = std::max(0.0, odom.linear_x);
  reference_[0].speed = v;
  for (int k = 0; k < n; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    // Feedforward: the model's own steady-state steering on the curvature, plus the understeer it
    // does not explain (estimated online).
    const double model_steering = use_dynamic_
                                      ? SteadyCornering(v, curvature, params_.dynamic).steering
                                      : std::atan(params_.model.wheelbase * curvature);
    double feedforward = model_steering;
    if (envelope_feedforward_) {
      // The bank toward the turn's inside (TUM's banking < 0 lowers the left side).
      feedforward = params_.limits.envelope->SteadySteering(
          v, curvature >= 0.0 ? -banking : banking, v * v * curvature);
    }
    reference_input_[ku].steering = feedforward + understeer_ * v * v * curvature;
    steering_offset_[ku] =
        envelope_feedforward_ ? reference_input_[ku].steering - model_steering : 0.0;
    double low = params_.min_acceleration, high = params_.max_acceleration;
    if (params_.use_grip_limits) {
      // The point mass's limits on a flat road: headroom for a model that does not know grip
      // (a banked turn holds more). The envelope is the car's own limit: on the road's bank.
      const LinePoint here{1.0, curvature, params_.limits.envelope ? banking : 0.0, 0.0};
      high = std::min(high, std::max(0.0, AccelerationLimit(here, v * v, params_.limits)));
      low = std::max(low, -DecelerationLimit(here, v * v, params_.limits));
    }
    accel_low_[ku] = low;
    accel_high_[ku] = high;
    s += std::max(v, 0.5) * dt;
    double next_speed = 0.0;
    sample(s, reference_[ku].yaw, reference_[ku + 1], curvature, next_speed);
    curvature_[ku + 1] = curvature;
    const double v_next = std::clamp(next_speed, v + low * dt, v + high * dt);
    reference_input_[ku].acceleration = (v_next - v) / dt;
    reference_[ku + 1].speed = v_next;
    v = v_next;
  }
  return true;
}

template <int NX>
void MpcController::Condense(Horizon<NX>& hz, double last_steering) {
  using Vector = Eigen::Matrix<double, NX, 1>;
  using Matrix = Eigen::Matrix<double, NX, NX>;
  const int n = params_.horizon;
  const double dt = params_.dt;
  const MpcWeights& w = params_.weights;
  Vector free = hz.x0_error;
  hz.su.setZero();
  DynamicVector dynamic_here;  // x̄_k of the dynamic model, carried to the next step
  if constexpr (NX == 6) dynamic_here = DynamicReference(0);
  for (int k = 0; k < n; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    const BicycleState& r = reference_[ku + 1];
    // The model's own input for the command's feedforward (the offset: SteeringFeedforward).
    BicycleInput model_input = reference_input_[ku];
    model_input.steering -= steering_offset_[ku];
    if constexpr (NX == 4) {
      const BicycleLinearization l = Linearize(reference_[ku], model_input, params_.model, dt);
      hz.a[ku] = l.a;
      hz.b[ku] = l.b;
      hz.residual[ku] = l.next - BicycleVector(r.x, r.y, r.yaw, r.speed);
    } else {
      const DynamicLinearization l =
          LinearizeDynamic(dynamic_here, model_input, params_.dynamic, dt);
      const DynamicVector dynamic_next = DynamicReference(k + 1);
      hz.a[ku] = l.a;
      hz.b[ku] = l.b;
      hz.residual[ku] = l.next - dynamic_next;
      dynamic_here = dynamic_next;
    }
    const Matrix& a = hz.a[ku];
    free = a * free + hz.residual[ku];
    hz.free.template segment<NX>(NX * k) = free;
    if (k > 0) {
      hz.su.block(NX * k, 0, NX, 2 * k).noalias() = a * hz.su.block(NX * (k - 1), 0, NX, 2 * k);
    }
    hz.su.template block<NX, 2>(NX * k, 2 * k) = hz.b[ku];
    // Position error in the reference's frame: longitudinal and lateral weights.
    const double c = std::cos(r.yaw), sn = std::sin(r.yaw);
    Eigen::Matrix2d rot;
    rot << c, sn, -sn, c;
    Matrix q = Matrix::Zero();
    q.template topLeftCorner<2, 2>() =
        rot.transpose() * Eigen::Vector2d(w.longitudinal, w.lateral).asDiagonal() * rot;
    q(2, 2) = w.heading;
    q(3, 3) = w.speed;
    if constexpr (NX == 6) {
      q(4, 4) = w.lateral_velocity;
      q(5, 5) = w.yaw_rate;
    }
    hz.q[ku] = q;
  }
  // ½ Σ_k (free_k + Σ_j Su_kj u_j)ᵀ Q_k (…) in O(N²) 4 × 2 blocks instead of O(N³) products
  // (the condensing of Frison & Jørgensen / Axehill): with Φ(k, j) = A_k ⋯ A_{j+1} and
  // Su_kj = Φ(k, j) B_j, the cost-to-go P_j = Σ_{k≥j} Φ(k, j)ᵀ Q_k Φ(k, j) obeys
  // P_j = Q_j + A_{j+1}ᵀ P_{j+1} A_{j+1}; then column block j of H is H_jj = B_jᵀ P_j B_j and,
  // going back, G ← A_{i+1}ᵀ G, H_ij = B_iᵀ G from G = P_j B_j; and f_i = B_iᵀ g_i with
  // g_i = Q_i free_i + A_{i+1}ᵀ g_{i+1}.
  Eigen::MatrixXd& h = qp_.hessian;
  Eigen::VectorXd& f = qp_.linear;
  Vector g_free = Vector::Zero();
  for (int j = n - 1; j >= 0; --j) {
    const auto ju = static_cast<std::size_t>(j);
    if (j == n - 1) {
      hz.p[ju] = hz.q[ju];
      g_free = hz.q[ju] * hz.free.template segment<NX>(NX * j);
    } else {
      const Matrix& a_next = hz.a[ju + 1];
      hz.p[ju].noalias() = hz.q[ju] + a_next.transpose() * hz.p[ju + 1] * a_next;
      g_free = hz.q[ju] * hz.free.template segment<NX>(NX * j) + a_next.transpose() * g_free;
    }
    f.segment<2>(2 * j).noalias() = hz.b[ju].transpose() * g_free;
  }
  for (int j = 0; j < n; ++j) {
    const auto ju = static_cast<std::size_t>(j);
    Eigen::Matrix<double, NX, 2> g = hz.p[ju] * hz.b[ju];
    h.block<2, 2>(2 * j, 2 * j).noalias() = hz.b[ju].transpose() * g;
    for (int i = j - 1; i >= 0; --i) {
      const auto iu = static_cast<std::size_t>(i);
      g = hz.a[iu + 1].transpose() * g;
      const Eigen::Matrix2d hij = hz.b[iu].transpose() * g;
      h.block<2, 2>(2 * i, 2 * j) = hij;
      h.block<2, 2>(2 * j, 2 * i) = hij.transpose();
    }
  }
  // Input deviations and the steering rate (absolute steering δ̄_k + δδ_k against the one before).
  for (int k = 0; k < n; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    h(2 * k, 2 * k) += w.acceleration;
    h(2 * k + 1, 2 * k + 1) += w.steering;
    const int sk = 2 * k + 1;
    const double d = reference_input_[ku].steering -
                     (k == 0 ? last_steering : reference_input_[ku - 1].steering);
    h(sk, sk) += w.steering_rate;
    f[sk] += w.steering_rate * d;
    if (k > 0) {
      h(sk - 2, sk - 2) += w.steering_rate;
      h(sk, sk - 2) -= w.steering_rate;
      h(sk - 2, sk) -= w.steering_rate;
      f[sk - 2] -= w.steering_rate * d;
    }
  }
  // Constraint rows: a_k, δ_k, δ_k − δ_{k−1}, v_{k+1}; filled by rows, columns ascending, only
  // the non-zeros (a speed row's steering columns are exactly zero in the kinematic model).
  Eigen::SparseMatrix<double, Eigen::RowMajor>& cm = qp_.constraints;
  cm.setZero();
  const double rate = params_.max_steering_rate * dt;
  for (int k = 0; k < n; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    const BicycleInput& u = reference_input_[ku];
    cm.startVec(k);
    cm.insertBack(k, 2 * k) = 1.0;
    qp_.lower[k] = accel_low_[ku] - u.acceleration;
    qp_.upper[k] = accel_high_[ku] - u.acceleration;
  }
  for (int k = 0; k < n; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    const BicycleInput& u = reference_input_[ku];
    cm.startVec(n + k);
    cm.insertBack(n + k, 2 * k + 1) = 1.0;
    double deviation = INFINITY;
    if (params_.lateral_correction_accel > 0.0) {
      const double v = std::max(reference_[ku].speed, 1.0);
      deviation = std::atan(params_.model.wheelbase * params_.lateral_correction_accel / (v * v));
    }
    qp_.lower[n + k] = std::max(-params_.max_steering - u.steering, -deviation);
    qp_.upper[n + k] = std::min(params_.max_steering - u.steering, deviation);
    if (qp_.lower[n + k] > qp_.upper[n + k]) qp_.lower[n + k] = qp_.upper[n + k];
  }
  for (int k = 0; k < n; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    const BicycleInput& u = reference_input_[ku];
    cm.startVec(2 * n + k);
    if (k > 0) cm.insertBack(2 * n + k, 2 * k - 1) = -1.0;
    cm.insertBack(2 * n + k, 2 * k + 1) = 1.0;
    const double before = k == 0 ? last_steering : reference_input_[ku - 1].steering;
    qp_.lower[2 * n + k] = -rate - (u.steering - before);
    qp_.upper[2 * n + k] = rate - (u.steering - before);
  }
  for (int k = 0; k < n; ++k) {
    cm.startVec(3 * n + k);
    for (int j = 0; j <= 2 * k + 1; ++j) {  // Su is block lower-triangular
      const double c = hz.su(NX * k + 3, j);
      if (c != 0.0) cm.insertBack(3 * n + k, j) = c;
    }
    const double v_free = reference_[static_cast<std::size_t>(k + 1)].speed + hz.free[NX * k + 3];
    qp_.lower[3 * n + k] = -v_free;
    qp_.upper[3 * n + k] = params_.max_speed - v_free;
  }
  cm.finalize();
}

MpcResult MpcController::Control(const msgs::Odometry& odometry, const msgs::Trajectory& trajectory,
                                 double last_steering) {
  MpcResult result;
  const auto t0 = std::chrono::steady_clock::now();
  // Understeer from the last command and the yaw rate it produced.
  const double v_now = std::max(0.0, odometry.linear_x);
  const double lateral_accel = v_now * odometry.angular_z;
  // The dynamic model from its minimum speed up (its slip angles are singular at rest).
  use_dynamic_ = params_.vehicle_model == MpcModel::kDynamic && v_now >= params_.dynamic.min_speed;
  if (params_.understeer_adaptation > 0.0 && v_now > 10.0 && std::abs(lateral_accel) > 2.0) {
    const double curvature_now = odometry.angular_z / v_now;
    double model_steering = use_dynamic_
                                ? SteadyCornering(v_now, curvature_now, params_.dynamic).steering
                                : std::atan(params_.model.wheelbase * odometry.angular_z / v_now);
    double least = 0.0;
    if (envelope_feedforward_) {
      // What the car's steady state does not explain, either way. The road's bank is not known
      // here: the flat road's.
      model_steering = params_.limits.envelope->SteadySteering(v_now, 0.0, lateral_accel);
      least = -params_.max_understeer;
    }
    const double estimate =
        std::clamp((last_steering - model_steering) / lateral_accel, least, params_.max_understeer);
    understeer_ += params_.understeer_adaptation * (estimate - understeer_);
  }
  // Dead-time compensation: where the car will be when this command takes effect.
  msgs::Odometry start = odometry;
  if (params_.input_delay > 0.0) {
    BicycleState s{odometry.x, odometry.y, odometry.yaw, v_now};
    const int steps = std::max(1, static_cast<int>(std::ceil(params_.input_delay / 0.01)));
    const double h = params_.input_delay / steps;
    for (int i = 0; i < steps; ++i) {
      s = Step(s, {last_acceleration_, last_steering}, params_.model, h);
    }
    start.x = s.x;
    start.y = s.y;
    start.yaw = s.yaw;
    start.linear_x = std::max(0.0, s.speed);
  }
  if (!SampleReference(start, trajectory)) {
    result.message = "trajectory has fewer than 2 points";
    return result;
  }
  const BicycleState& r0 = reference_[0];
  last_steering_ = last_steering;
  if (use_dynamic_) {
    const DynamicVector x0 = DynamicReference(0);
    dynamic_.x0_error << start.x - r0.x, start.y - r0.y, WrapAngle(start.yaw - r0.yaw),
        start.linear_x - r0.speed, odometry.linear_y - x0[4], odometry.angular_z - x0[5];
    Condense(dynamic_, last_steering);
  } else {
    kinematic_.x0_error = BicycleVector(start.x - r0.x, start.y - r0.y,
                                        WrapAngle(start.yaw - r0.yaw), start.linear_x - r0.speed);
    Condense(kinematic_, last_steering);
  }
  const auto t1 = std::chrono::steady_clock::now();
  result.build_time = Seconds(t0, t1);

  const int n = params_.horizon;
  Eigen::VectorXd& u = u_;
  u.resize(2 * n);
  result.status = MpcStatus::kOk;
  if (params_.solver == MpcSolver::kUnconstrained) {
    llt_.compute(qp_.hessian);
    u = qp_.linear;
    llt_.solveInPlace(u);
    u = -u;
  } else {
    // Receding horizon: the last solution moved on by the time since it was computed, in steps of
    // dt (the controller runs at 50 Hz, a fifth of a 0.1 s step). A whole-step shift at every call
    // ran 29 ADMM iterations per step in the training race, this 20 (race 102.63 s, was 103.04).
    // Reusing it unshifted stopped ADMM after ~5 iterations at a solution accurate to its
    // tolerance but stale to drive with: the race took 114 s.
    if (x_.size() == 2 * n) {
      const double steps =
          std::clamp((odometry.stamp - last_stamp_) / params_.dt, 0.0, static_cast<double>(n));
      ShiftWarmStart(x_, 1, n, 2, steps);
      ShiftWarmStart(z_, 4, n, 1, steps);
      ShiftWarmStart(y_, 4, n, 1, steps);
    }
    last_stamp_ = odometry.stamp;
    const AdmmSummary summary = admm_.Solve(qp_, x_, z_, y_);
    result.qp_iterations = summary.iterations;
    if (summary.status == AdmmStatus::kInvalidInput) {
      result.status = MpcStatus::kBadReference;
      result.message = summary.message;
      x_.resize(0);
      return result;
    }
    if (summary.status != AdmmStatus::kSolved) {
      result.status = MpcStatus::kQpNotConverged;
      result.message = summary.message;
    }
    u = x_;
  }
  result.solve_time = Seconds(t1, std::chrono::steady_clock::now());

  const BicycleInput& u0 = reference_input_[0];
  const double rate = params_.max_steering_rate * params_.dt;
  result.command.stamp = odometry.stamp;
  result.command.acceleration = std::clamp(u0.acceleration + u[0], accel_low_[0], accel_high_[0]);
  result.command.steering_angle = std::clamp(
      std::clamp(u0.steering + u[1], u0.steering + qp_.lower[n], u0.steering + qp_.upper[n]),
      last_steering - rate, last_steering + rate);
  result.command.steering_angle =
      std::clamp(result.command.steering_angle, -params_.max_steering, params_.max_steering);
  last_acceleration_ = result.command.acceleration;
  return result;
}

std::vector<BicycleState> MpcController::Predicted() const {
  return use_dynamic_ ? Predicted(dynamic_) : Predicted(kinematic_);
}

template <int NX>
std::vector<BicycleState> MpcController::Predicted(const Horizon<NX>& hz) const {
  std::vector<BicycleState> predicted;
  if (u_.size() != hz.su.cols()) return predicted;
  const Eigen::VectorXd x = hz.free + hz.su * u_;
  for (int k = 0; k < params_.horizon; ++k) {
    const BicycleState& r = reference_[static_cast<std::size_t>(k + 1)];
    predicted.push_back(
        {r.x + x[NX * k], r.y + x[NX * k + 1], r.yaw + x[NX * k + 2], r.speed + x[NX * k + 3]});
  }
  return predicted;
}

Eigen::VectorXd MpcController::ReferenceExplicitInverse() const {
  return use_dynamic_ ? ExplicitInverse(dynamic_) : ExplicitInverse(kinematic_);
}

template <int NX>
Eigen::VectorXd MpcController::ExplicitInverse(const Horizon<NX>& hz) const {
  const int n = params_.horizon;
  const MpcWeights& w = params_.weights;
  // Dense prediction: Su(k, j) = A_k ⋯ A_{j+1} B_j, each block its own product.
  Eigen::MatrixXd su = Eigen::MatrixXd::Zero(NX * n, 2 * n);
  Eigen::MatrixXd sx = Eigen::MatrixXd::Zero(NX * n, NX);
  Eigen::VectorXd sc = Eigen::VectorXd::Zero(NX * n);
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j <= k; ++j) {
      Eigen::Matrix<double, NX, 2> block = hz.b[static_cast<std::size_t>(j)];
      for (int i = j + 1; i <= k; ++i) block = hz.a[static_cast<std::size_t>(i)] * block;
      su.block<NX, 2>(NX * k, 2 * j) = block;
      Eigen::Matrix<double, NX, 1> c = hz.residual[static_cast<std::size_t>(j)];
      for (int i = j + 1; i <= k; ++i) c = hz.a[static_cast<std::size_t>(i)] * c;
      sc.segment<NX>(NX * k) += c;
    }
    Eigen::Matrix<double, NX, NX> phi = Eigen::Matrix<double, NX, NX>::Identity();
    for (int i = 0; i <= k; ++i) phi = hz.a[static_cast<std::size_t>(i)] * phi;
    sx.block<NX, NX>(NX * k, 0) = phi;
  }
  Eigen::MatrixXd qbar = Eigen::MatrixXd::Zero(NX * n, NX * n);
  for (int k = 0; k < n; ++k)
    qbar.block<NX, NX>(NX * k, NX * k) = hz.q[static_cast<std::size_t>(k)];
  Eigen::MatrixXd rbar = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, 2 * n);  // steering differences
  Eigen::VectorXd d0 = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < n; ++k) {
    rbar(2 * k, 2 * k) = w.acceleration;
    rbar(2 * k + 1, 2 * k + 1) = w.steering;
    d(k, 2 * k + 1) = 1.0;
    if (k > 0) d(k, 2 * k - 1) = -1.0;
    d0[k] = reference_input_[static_cast<std::size_t>(k)].steering -
            (k == 0 ? last_steering_ : reference_input_[static_cast<std::size_t>(k - 1)].steering);
  }
  const Eigen::MatrixXd h = su.transpose() * qbar * su + rbar + w.steering_rate * d.transpose() * d;
  const Eigen::VectorXd f =
      su.transpose() * qbar * (sx * hz.x0_error + sc) + w.steering_rate * d.transpose() * d0;
  return -(h.inverse() * f);
}

}  // namespace slipstream
