#include "planning/lateral_plan.h"

#include <algorithm>
#include <cmath>

#include "geometry/angles.h"
#include "raceline/speed_profile.h"

namespace slipstream {
namespace {

std::size_t Index(EgoLane line) { return static_cast<std::size_t>(line); }

// q(a) and its two derivatives.
LateralSample Quintic(const std::array<double, 6>& q, double a) {
  LateralSample r;
  r.d = q[0] + a * (q[1] + a * (q[2] + a * (q[3] + a * (q[4] + a * q[5]))));
  r.d1 = q[1] + a * (2.0 * q[2] + a * (3.0 * q[3] + a * (4.0 * q[4] + a * 5.0 * q[5])));
  r.d2 = 2.0 * q[2] + a * (6.0 * q[3] + a * (12.0 * q[4] + a * 20.0 * q[5]));
  return r;
}

}  // namespace

double TransitionDistance(const LateralPlan& plan, const LineTable& table, double s) {
  return PeriodicDifference(s, plan.s_start, table.length);
}

bool InTransition(const LateralPlan& plan, const LineTable& table, double s) {
  if (plan.length <= 0.0) return false;
  const double a = TransitionDistance(plan, table, s);
  return a >= 0.0 && a < plan.length;
}

LateralSample LineOffsetAt(const LineTable& table, EgoLane line, double s) {
  const std::vector<double>& d = table.d[Index(line)];
  const double h = table.spacing;
  const double lo = table.At(d, s - h), mid = table.At(d, s), hi = table.At(d, s + h);
  return {mid, (hi - lo) / (2.0 * h), (hi - 2.0 * mid + lo) / (h * h)};
}

LateralSample TargetOffsetAt(const LateralPlan& plan, const LineTable& table, double s) {
  LateralSample line = LineOffsetAt(table, plan.target, s);
  line.d += plan.offset;
  return line;
}

double PlanD(const LateralPlan& plan, const LineTable& table, double s) {
  const double line = table.At(table.d[Index(plan.target)], s) + plan.offset;
  if (!InTransition(plan, table, s)) return line;
  const double a = TransitionDistance(plan, table, s);
  const std::array<double, 6>& q = plan.q;
  return line + q[0] + a * (q[1] + a * (q[2] + a * (q[3] + a * (q[4] + a * q[5]))));
}

LateralSample PlanOffsetAt(const LateralPlan& plan, const LineTable& table, double s) {
  const LateralSample line = TargetOffsetAt(plan, table, s);
  if (!InTransition(plan, table, s)) return line;
  const LateralSample q = Quintic(plan.q, TransitionDistance(plan, table, s));
  return {line.d + q.d, line.d1 + q.d1, line.d2 + q.d2};
}

double PlanSpeedAt(const LateralPlan& plan, const LineTable& table, double s) {
  const double target = table.At(table.speed[Index(plan.target)], s);
  if (!InTransition(plan, table, s)) return target;
  double v = target;
  for (std::size_t k = 0; k < 4; ++k) {
    if ((plan.speed_lines >> k) & 1U) v = std::min(v, table.At(table.speed[k], s));
  }
  return std::min(v, PlanGripSpeedAt(plan, table, s));
}

double PlanCurvatureAt(const LateralPlan& plan, const LineTable& table, double s) {
  double curvature = table.At(table.line_curvature[Index(plan.target)], s);
  if (InTransition(plan, table, s)) {
    curvature += Quintic(plan.q, TransitionDistance(plan, table, s)).d2;
  }
  return curvature;
}

double PlanGripSpeedAt(const LateralPlan& plan, const LineTable& table, double s) {
  LinePoint bent;
  bent.ds = table.spacing;
  bent.curvature = PlanCurvatureAt(plan, table, s);
  bent.banking = table.At(table.banking, s);
  bent.grade = table.At(table.grade, s);
  return table.speed_scale * std::max(LateralSpeedLimit(bent, table.profile), 0.0);
}

LateralPlan MakeTransition(const LineTable& table, double s_start, const LateralSample& from,
                           EgoLane target, double length, std::uint8_t speed_lines, double offset) {
  LateralPlan plan;
  plan.target = target;
  plan.offset = offset;
  plan.s_start = WrapPeriodic(s_start, table.length);
  plan.length = length;
  plan.speed_lines = static_cast<std::uint8_t>(speed_lines | (1U << Index(target)));
  // q = from − line at the start, to zero with zero slope and curvature at a = length.
  const LateralSample line = TargetOffsetAt(plan, table, s_start);
  const double q0 = from.d - line.d, q1 = from.d1 - line.d1, q2 = 0.5 * (from.d2 - line.d2);
  const double L = length;
  const double r0 = -(q0 + q1 * L + q2 * L * L), r1 = -(q1 + 2.0 * q2 * L), r2 = -2.0 * q2;
  plan.q = {q0,
            q1,
            q2,
            (10.0 * r0 - 4.0 * r1 * L + 0.5 * r2 * L * L) / (L * L * L),
            (-15.0 * r0 + 7.0 * r1 * L - r2 * L * L) / (L * L * L * L),
            (6.0 * r0 - 3.0 * r1 * L + 0.5 * r2 * L * L) / (L * L * L * L * L)};
  return plan;
}

double MinTransitionLength(double shift, double speed, double lateral_accel) {
  return std::max(speed, 1.0) * std::sqrt(10.0 / std::sqrt(3.0) * std::abs(shift) / lateral_accel);
}

}  // namespace slipstream
