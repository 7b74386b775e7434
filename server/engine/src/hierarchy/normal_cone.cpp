#include "src/hierarchy/normal_cone.h"

#include <algorithm>
#include <cmath>

namespace luxbound {

double angle_between(const Vec3& a, const Vec3& b) {
  return std::atan2(norm(cross(a, b)), dot(a, b));
}

NormalCone NormalCone::around(std::span<const Vec3> normals, std::span<const double> weights) {
  NormalCone cone;
  Vec3 sum;
  double total = 0;
  for (size_t i = 0; i < normals.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    sum += normals[i] * w;
    total += w;
  }
  const double len = norm(sum);
  // A mean this short (normals nearly cancelling) gives no useful axis: keep the sphere.
  if (normals.empty() || !(len > 1e-6 * total)) return cone;
  cone.axis = sum / len;
  double widest = 0;
  for (const Vec3& n : normals) widest = std::max(widest, angle_between(cone.axis, n));
  cone.half_angle = std::min(std::numbers::pi, widest + kMargin);
  return cone;
}

}  // namespace luxbound
