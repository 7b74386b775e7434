// The opening's pieces: weights are the exact area shares, covers contain their piece and
// inner polygons lie inside it, checked by dense sampling of each piece's own region.
#include "src/luminaire/opening_pieces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "support/random_geometry.h"

namespace luxbound {
namespace {

constexpr double kPi = std::numbers::pi;

Luminaire with_opening(LuminousArea o) {
  Luminaire l;
  l.position = {0.4, -0.3, 2.5};
  l.aim = {0.3, 0.2, -1};
  l.c0 = {1, 1, 0};
  l.model = LuminaireModel::kArea;
  l.opening = o;
  return l;
}

// Whether q (in the opening's plane) is inside the convex polygon, within `slack` (m).
bool inside(const std::vector<Vec3>& poly, const Vec3& n, const Vec3& q, double slack) {
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec3 a = poly[i], b = poly[(i + 1) % poly.size()];
    if (dot(cross(b - a, q - a), n) < -slack * norm(b - a)) return false;
  }
  return true;
}

// The piece's region in the opening's plane, from its parameters (written here).
Vec3 piece_point(const OpeningFrame& f, const OpeningPiece& p, double u, double v) {
  if (!f.disk) {
    const double a = p.s0 + (p.s1 - p.s0) * u, b = p.t0 + (p.t1 - p.t0) * v;
    return f.centre + f.along * a + f.across * b;
  }
  const double r = p.s0 + (p.s1 - p.s0) * u, phi = p.t0 + (p.t1 - p.t0) * v;
  return f.centre + f.along * (r * std::cos(phi)) + f.across * (r * std::sin(phi));
}

// Every piece down to `depth` splits, collected with a check at each.
void walk(const OpeningFrame& f, const OpeningPiece& p, int depth,
          const std::function<void(const OpeningPiece&)>& check) {
  check(p);
  if (depth == 0) return;
  double children = 0;
  for (const OpeningPiece& c : split_piece(f, p)) {
    children += c.weight;
    walk(f, c, depth - 1, check);
  }
  EXPECT_NEAR(children, p.weight, 1e-14);
}

TEST(OpeningPiecesTest, FrameFacesAimAndTheAreaIsTheShapes) {
  const OpeningFrame r = opening_frame(with_opening({1.2, 0.3, false}));
  EXPECT_NEAR(r.area, 0.36, 1e-15);
  EXPECT_NEAR(dot(cross(r.along, r.across), r.normal), 1, 1e-15);
  EXPECT_NEAR(dot(r.along, r.normal), 0, 1e-15);
  EXPECT_GT(dot(r.along, Vec3{1, 1, 0}), 0);  // the length runs along c0
  const OpeningFrame d = opening_frame(with_opening({0.5, 0.5, true}));
  EXPECT_NEAR(d.area, kPi * 0.0625, 1e-15);
}

TEST(OpeningPiecesTest, CoversContainAndInnerPolygonsLieInsideTheirPieces) {
  for (const LuminousArea o : {LuminousArea{1.2, 0.3, false}, LuminousArea{0.5, 0.5, true}}) {
    const OpeningFrame f = opening_frame(with_opening(o));
    int pieces = 0, with_inner = 0;
    walk(f, whole_opening(f), 5, [&](const OpeningPiece& p) {
      ++pieces;
      constexpr int n = 24;
      for (int i = 0; i <= n; ++i) {
        for (int j = 0; j <= n; ++j) {
          const Vec3 q = piece_point(f, p, double(i) / n, double(j) / n);
          ASSERT_TRUE(inside(p.cover, f.normal, q, 1e-13)) << o.disk << " " << i << " " << j;
        }
      }
      if (p.inner.empty()) return;
      ++with_inner;
      // Points of the inner polygon (its vertices and their blends) lie in the piece.
      for (size_t a = 0; a < p.inner.size(); ++a) {
        for (size_t b = 0; b < p.inner.size(); ++b) {
          for (double t = 0; t <= 1; t += 0.125) {
            const Vec3 q = p.inner[a] * (1 - t) + p.inner[b] * t - f.centre;
            const double x = dot(q, f.along), y = dot(q, f.across);
            if (!f.disk) {
              ASSERT_GE(x, p.s0 - 1e-15);
              ASSERT_LE(x, p.s1 + 1e-15);
              ASSERT_GE(y, p.t0 - 1e-15);
              ASSERT_LE(y, p.t1 + 1e-15);
            } else {
              const double r = std::hypot(x, y);
              ASSERT_GE(r, p.s0 * (1 - 1e-12));
              ASSERT_LE(r, p.s1 * (1 + 1e-12));
              if (p.t1 - p.t0 < 2 * kPi && r > 1e-12) {  // the angle from the sector's middle
                const double off = std::remainder(std::atan2(y, x) - (p.t0 + p.t1) / 2, 2 * kPi);
                ASSERT_LE(std::fabs(off), (p.t1 - p.t0) / 2 + 1e-12);
              }
            }
          }
        }
      }
    });
    EXPECT_GT(pieces, 60);
    EXPECT_GT(with_inner, pieces / 2);
  }
}

TEST(OpeningPiecesTest, WeightsAreTheAreaShares) {
  const OpeningFrame f = opening_frame(with_opening({0.5, 0.5, true}));
  const OpeningPiece whole = whole_opening(f);
  EXPECT_EQ(whole.weight, 1);
  double sum = 0;
  for (const OpeningPiece& s : split_piece(f, whole)) {
    sum += s.weight;
    // A sector's share by its own integral: angle / (2 pi) times the radial share.
    const double share = (s.t1 - s.t0) / (2 * kPi) * (s.s1 * s.s1 - s.s0 * s.s0) / (0.25 * 0.25);
    EXPECT_NEAR(s.weight, share, 1e-15);
  }
  EXPECT_NEAR(sum, 1, 1e-14);
}

}  // namespace
}  // namespace luxbound
