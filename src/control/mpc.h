#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "common/enum_names.h"
#include "control/dynamic_bicycle.h"
#include "control/kinematic_bicycle.h"
#include "msgs/control_command.h"
#include "msgs/odometry.h"
#include "msgs/trajectory.h"
#include "optim/admm_qp.h"
#include "raceline/speed_profile.h"

namespace slipstream {

/// Quadratic weights of the MPC, on the errors against the reference in its own frame.
struct MpcWeights {
  double lateral = 4.0 / 3.0;        ///< per m²
  double longitudinal = 0.04 / 3.0;  ///< per m² (a time-parametrised reference: little)
  double heading = 4.0 / 3.0;        ///< per rad²
  double speed = 0.5;                ///< per (m/s)²
  double acceleration = 0.05;        ///< per (m/s²)² of deviation from the reference's
  double steering = 1.0;  ///< per rad² of deviation from the reference's (curvature feedforward)
  double steering_rate = 50.0;    ///< per (rad/step)²
  double lateral_velocity = 0.0;  ///< per (m/s)² of base_link's side slip (dynamic model only)
  double yaw_rate = 0.0;          ///< per (rad/s)² (dynamic model only)

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("lateral", lateral);
    a.Visit("longitudinal", longitudinal);
    a.Visit("heading", heading);
    a.Visit("speed", speed);
    a.Visit("acceleration", acceleration);
    a.Visit("steering", steering);
    a.Visit("steering_rate", steering_rate);
    a.Visit("lateral_velocity", lateral_velocity);
    a.Visit("yaw_rate", yaw_rate);
  }
};

/// Our baseline tuning (the weights above).
MpcWeights BaselineWeights();
/// The paper's tuning relative to the baseline: position and heading weights −25 %, longitudinal
/// velocity ×20 ("to prioritize maintaining speed over trajectory precision", §III-D).
MpcWeights PaperWeights();

enum class MpcSolver {
  kUnconstrained,  ///< Cholesky of the condensed Hessian, inputs clipped to their box afterwards
  kConstrained,    ///< box on a and δ, steering rate and speed, by ADMM, warm-started
};

enum class MpcModel {
  kKinematic,  ///< kinematic bicycle (x, y, ψ, v): Autoware.Auto's model
  kDynamic,    ///< dynamic bicycle with linear tires (x, y, ψ, v, u_y, r), kinematic below its min
               ///< speed
};
/// Where the steering's feedforward comes from.
enum class SteeringFeedforward {
  /// The MPC model's own steady state on the reference's curvature (atan(L κ), or the linear-tire
  /// dynamic model's), plus the understeer estimated online: the paper's.
  kModel,
  /// The car's steady state from its vehicle file (the g-g-v envelope's steering table: the
  /// simulator's single-track model with its Pacejka tires, load transfer and downforce, on the
  /// road's bank), plus the understeer it does not explain, estimated online. The MPC's model is
  /// linearized at its own steering for the same curvature (the difference is an input offset,
  /// Maeder & Morari's offset-free MPC), so its prediction agrees with the reference and the QP
  /// does not undo the feedforward. Needs planning.lines.speed_model envelope.
  kEnvelope,
};

inline constexpr EnumNames<SteeringFeedforward, 2> kSteeringFeedforwardNames{
    {{SteeringFeedforward::kModel, "model"}, {SteeringFeedforward::kEnvelope, "envelope"}}};

inline constexpr EnumNames<MpcSolver, 2> kMpcSolverNames{
    {{MpcSolver::kConstrained, "constrained"}, {MpcSolver::kUnconstrained, "unconstrained"}}};
inline constexpr EnumNames<MpcModel, 2> kMpcModelNames{
    {{MpcModel::kKinematic, "kinematic"}, {MpcModel::kDynamic, "dynamic"}}};

struct MpcParams {
  int horizon = 30;  ///< N steps
  double dt = 0.1;   ///< s per step
  MpcWeights weights = PaperWeights();
  MpcSolver solver = MpcSolver::kConstrained;
  BicycleParams model;  ///< the kinematic model (and the wheelbase the feedforward uses)
  MpcModel vehicle_model = MpcModel::kKinematic;
  DynamicBicycleParams dynamic;    ///< the dynamic model's car
  double min_acceleration = -9.0;  ///< m/s²
  double max_acceleration = 6.0;
  double max_steering = 0.279;      ///< rad
  double max_steering_rate = 0.58;  ///< rad/s
  double max_speed = 48.0;          ///< m/s
  /// Bound each step's acceleration by what the tires leave after cornering at the reference's
  /// curvature and speed: a kinematic model does not know grip, and a car asked for full throttle
  /// in a corner slides. With the point mass on a flat road (headroom: a banked turn holds more);
  /// with `limits.envelope`, the car's own envelope on the road's bank (TrajectoryPoint::banking).
  bool use_grip_limits = true;
  SpeedProfileParams limits;
  /// The steering may deviate from the reference's (its curvature feedforward, which the speed
  /// profile made feasible, banking included) by at most what adds this lateral acceleration at
  /// the step's speed: |δ − δ̄| ≤ atan(L a / v²). A kinematic model would otherwise ask for any
  /// curvature at any speed — 0.17 rad at 38 m/s is 80 m/s² — to close a lateral error, and the
  /// car spins. 0 disables.
  double lateral_correction_accel = 4.0;
  /// Offset-free steering: the car's understeer K (rad per m/s² of lateral acceleration) is
  /// estimated from the odometry — the steering applied minus the kinematic steering of the yaw
  /// rate measured, over the lateral acceleration — and added to the feedforward,
  /// δ̄ = atan(L κ) + K v² κ. The kinematic model has no tire slip; the car at the grip limit needs
  /// two to three times the kinematic steering. 0 disables.
  /// Dead-time compensation, s: the MPC starts from the state predicted this far ahead with the
  /// commands already sent. Off by default: with the AV-21's 0.04 s delay + 0.05 s lag, 0.09 s
  /// made the free lap no better in our runs.
  double input_delay = 0.0;
  SteeringFeedforward steering_feedforward = SteeringFeedforward::kModel;
  double understeer_adaptation = 0.02;  ///< low-pass weight of each new estimate, per control step
  double max_understeer = 0.02;         ///< rad / (m/s²)
  AdmmOptions qp;

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("horizon", horizon);
    a.Visit("dt", dt);
    a.Visit("weights", weights);
    a.Visit("solver", solver, kMpcSolverNames);
    a.Visit("model", vehicle_model, kMpcModelNames);
    a.Visit("min_acceleration", min_acceleration);
    a.Visit("max_acceleration", max_acceleration);
    a.Visit("use_grip_limits", use_grip_limits);
    a.Visit("lateral_correction_accel", lateral_correction_accel);
    a.Visit("input_delay", input_delay);
    a.Visit("steering_feedforward", steering_feedforward, kSteeringFeedforwardNames);
    a.Visit("understeer_adaptation", understeer_adaptation);
    a.Visit("max_understeer", max_understeer);
    a.Visit("qp", qp);
    // model (the wheelbase), dynamic, limits and the steering and speed limits are the car's:
    // ApplyVehicle sets them from the vehicle file.
  }
};

std::string Validate(const MpcParams& params);

enum class MpcStatus { kOk, kQpNotConverged, kBadReference };

struct MpcResult {
  MpcStatus status = MpcStatus::kBadReference;
  std::string message;
  msgs::ControlCommand command;
  int qp_iterations = 0;
  double build_time = 0.0;  ///< s, linearization and condensing
  double solve_time = 0.0;  ///< s, the QP
};

/// Linear time-varying MPC on the kinematic bicycle (the model of Autoware.Auto's mpc_controller)
/// or the dynamic one (params.vehicle_model): the reference is the trajectory sampled in time at
/// its own speeds, the model linearized along it, the states eliminated (condensed QP in the 2N
/// inputs, whatever the model; the block structure of the prediction is used directly, O(N²)
/// NX × 2 blocks instead of dense products).
/// Buffers and the warm start are kept between calls: no allocation after the first call.
class MpcController {
 public:
  explicit MpcController(const MpcParams& params);
  /// `last_steering` is the steering commanded last (the start of the rate constraint).
  MpcResult Control(const msgs::Odometry& odometry, const msgs::Trajectory& trajectory,
                    double last_steering);
  /// Forgets the warm start, the understeer estimate and the last command: the next call starts
  /// cold, as after construction (a restart, a jump of the car).
  void Reset();
  const MpcParams& params() const { return params_; }
  double understeer() const { return understeer_; }
  /// The last call's reference x̄_0 .. x̄_N.
  const std::vector<BicycleState>& reference() const { return reference_; }
  /// The last call's predicted states x_1 .. x_N (the linear model under its solution); computed
  /// on request, so that a control step that nobody logs does not pay for it.
  std::vector<BicycleState> Predicted() const;

  /// The condensed QP of the last call: ½ Uᵀ H U + fᵀ U over the input deviations U, with its
  /// constraint rows (for tests).
  const SparseQp& last_qp() const { return qp_; }

  /// The benchmark's reference: the last call's QP built the straightforward way (each block of the
  /// prediction matrix as a product of A's, dense block-diagonal weight matrices, dense products)
  /// and solved by the explicit inverse U = −H⁻¹ f, as Autoware.AI's "unconstraint" solver. Returns
  /// U; equals the unconstrained solution of last_qp() up to rounding.
  Eigen::VectorXd ReferenceExplicitInverse() const;

 private:
  // The prediction over the horizon for a model of NX states: A_k, B_k, residuals, weights, the
  // condensing's cost-to-go, the input-to-state prediction and the free response.
  template <int NX>
  struct Horizon {
    std::vector<Eigen::Matrix<double, NX, NX>> a, q, p;
    std::vector<Eigen::Matrix<double, NX, 2>> b;
    std::vector<Eigen::Matrix<double, NX, 1>> residual;  // next(x̄_k, ū_k) − x̄_{k+1}
    Eigen::MatrixXd su;                                  // NX N × 2N, lower block-triangular
    Eigen::VectorXd free;                                // NX N
    Eigen::Matrix<double, NX, 1> x0_error;
    void Resize(int n);
  };

  bool SampleReference(const msgs::Odometry& odometry, const msgs::Trajectory& trajectory);
  DynamicVector DynamicReference(int k) const;
  template <int NX>
  void Condense(Horizon<NX>& horizon, double last_steering);
  template <int NX>
  std::vector<BicycleState> Predicted(const Horizon<NX>& horizon) const;
  template <int NX>
  Eigen::VectorXd ExplicitInverse(const Horizon<NX>& horizon) const;

  MpcParams params_;
  AdmmQpSolver admm_;
  SparseQp qp_;
  std::vector<BicycleState> reference_;        // N + 1
  std::vector<BicycleInput> reference_input_;  // N
  // Per step: the feedforward's steering minus the MPC model's own steady steering (0 under
  // SteeringFeedforward::kModel); the model is linearized at reference_input_ less this.
  std::vector<double> steering_offset_;
  bool envelope_feedforward_ = false;  // kEnvelope, and the envelope has its steering table
  std::vector<double> curvature_;      // N + 1, the reference's
  std::vector<double> accel_low_, accel_high_;  // N, per-step acceleration bounds
  Horizon<4> kinematic_;
  Horizon<6> dynamic_;
  bool use_dynamic_ = false;  // the last call's model
  double last_steering_ = 0.0;
  double understeer_ = 0.0;
  double last_acceleration_ = 0.0;
  double last_stamp_ = 0.0;    // of the last solve, for the warm start's shift
  Eigen::VectorXd x_, z_, y_;  // warm start
  Eigen::VectorXd u_;          // the last solution
  Eigen::LLT<Eigen::MatrixXd> llt_;
};

}  // namespace slipstream
