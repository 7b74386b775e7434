// Seeded random geometry for property tests: reproducible across runs and machines built with
// the same compiler (draws inside one call's argument list happen in the compiler's order).
#pragma once

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "luxbound/tangent_frame.h"
#include "luxbound/vec3.h"

namespace luxbound::testing {

class RandomGeometry {
 public:
  explicit RandomGeometry(uint64_t seed) : rng_(seed) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(rng_); }
  double log_uniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<>(lo, hi)(rng_); }
  bool chance(double p) { return uniform(0, 1) < p; }

  Vec3 unit_vector() {
    const double z = uniform(-1, 1), phi = uniform(0, 2 * std::numbers::pi);
    const double s = std::sqrt(1 - z * z);
    return {s * std::cos(phi), s * std::sin(phi), z};
  }
  Vec3 point_in_box(double half) {
    return {uniform(-half, half), uniform(-half, half), uniform(-half, half)};
  }

  // A convex polygon with `sides` vertices (3 or 4 in the main sweeps), centred at `centre`,
  // counter-clockwise around `normal`, of size ~`size` and aspect ratio `aspect` (<= 1).
  std::vector<Vec3> convex_polygon(const Vec3& centre, const Vec3& normal, int sides, double size,
                                   double aspect) {
    const TangentFrame f = TangentFrame::from_normal(normal);
    const double spin = uniform(0, 2 * std::numbers::pi);
    std::vector<double> angles;
    for (int i = 0; i < sides; ++i) {
      const double jitter = uniform(-0.3, 0.3) * 2 * std::numbers::pi / sides;
      angles.push_back(spin + 2 * std::numbers::pi * i / sides + jitter);
    }
    std::vector<Vec3> v;
    for (double a : angles) {
      const Vec2 q{size * std::cos(a), size * aspect * std::sin(a)};
      v.push_back(f.from_plane(q, centre));
    }
    return v;
  }

 private:
  std::mt19937_64 rng_;
};

}  // namespace luxbound::testing
