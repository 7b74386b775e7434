#include "render/src/luminaire_outline.h"

#include <cmath>
#include <numbers>

namespace luxbound::render {

std::vector<Vec3> luminaire_outline(const Luminaire& l) {
  const Vec3 n = l.aim / norm(l.aim);
  const Vec3 c0 = l.c0 - n * dot(l.c0, n);
  const Vec3 u = c0 / norm(c0);
  const Vec3 v = cross(n, u);  // u x v = n: counter-clockwise seen from the front
  const LuminousArea& o = l.opening;
  std::vector<Vec3> out;
  if (o.disk && o.length > 0) {
    constexpr int kSides = 24;
    const double r = o.length / 2;
    for (int k = 0; k < kSides; ++k) {
      const double a = 2 * std::numbers::pi * k / kSides;
      out.push_back(l.position + u * (r * std::cos(a)) + v * (r * std::sin(a)));
    }
    return out;
  }
  const bool sized = o.length > 0 && o.width > 0;
  const double a = (sized ? o.length : kLuminaireMarkerSide) / 2;
  const double b = (sized ? o.width : kLuminaireMarkerSide) / 2;
  for (const auto& [su, sv] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
    out.push_back(l.position + u * (su * a) + v * (sv * b));
  }
  return out;
}

}  // namespace luxbound::render
