#include "geometry/sampled_frenet.h"

#include <cmath>

namespace slipstream {

SampledFrenet::SampledFrenet(const FrenetFrame& frame, double spacing) : length_(frame.Length()) {
  const auto n = static_cast<std::size_t>(std::max(3.0, std::ceil(length_ / spacing)));
  spacing_ = length_ / static_cast<double>(n);  // a whole number of samples around the loop
  position_.resize(n);
  tangent_.resize(n);
  curvature_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    Vec2 p, d1, d2;
    frame.curve().Derivatives(static_cast<double>(k) * spacing_, p, d1, d2);
    position_[k] = p;
    tangent_[k] = d1 / Norm(d1);
    curvature_[k] = Cross(d1, d2) / std::pow(Norm(d1), 3);
  }
}

std::optional<FrenetPoint> SampledFrenet::Project(const Vec2& p_map, double s_hint,
                                                  int max_steps) const {
  if (position_.empty() || !std::isfinite(s_hint)) return std::nullopt;
  const auto n = static_cast<long>(position_.size());
  long k = std::lround(s_hint / spacing_) % n;
  if (k < 0) k += n;
  const double half = 0.5 * spacing_;
  int last_step = 0;
  for (int it = 0; it <= max_steps; ++it) {
    const auto i = static_cast<std::size_t>(k);
    const Vec2 r = p_map - position_[i];
    const double t = Dot(r, tangent_[i]);
    const int step = t > half ? 1 : (t < -half ? -1 : 0);
    // A step back where the last went forward: the point's foot is between two samples whose
    // normals fan out (beyond the centre of curvature no sample owns it); take the nearer.
    if (step == 0 || step == -last_step) {
      // Along a curve a point d to the left moves (1 − κ d) metres per metre of arc.
      const double d = Cross(tangent_[i], r);
      double s = static_cast<double>(k) * spacing_ + t / (1.0 - curvature_[i] * d);
      s = std::fmod(s, length_);
      if (s < 0.0) s += length_;
      return FrenetPoint{s, d};
    }
    last_step = step;
    k = (k + step + n) % n;
  }
  return std::nullopt;
}

}  // namespace slipstream
