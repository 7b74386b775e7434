// Random receiver/emitter pairs for the bound-validity sweep and the tightness benchmark:
// general placements, near contact, shared edges, emitters partly behind the receiver's
// plane, parallel emitters, small emitters close by, small receivers far away, and emitters
// piercing the receiver, each under a random rigid motion.
#pragma once

#include <string>
#include <vector>

#include "support/random_geometry.h"

namespace luxbound::testing {

struct PairCase {
  std::vector<Vec3> receiver;  // 3 or 4 vertices, counter-clockwise from its front
  std::vector<Vec3> emitter;   // 3 to 5 vertices
  std::string kind;
};

inline constexpr int kPairKinds = 8;

class RigidMotion {
 public:
  explicit RigidMotion(RandomGeometry& rg) : frame_(TangentFrame::from_normal(rg.unit_vector())) {
    shift_ = rg.point_in_box(3);
  }
  Vec3 operator()(const Vec3& p) const {
    return shift_ + frame_.u * p.x + frame_.v * p.y + frame_.n * p.z;
  }

 private:
  TangentFrame frame_;
  Vec3 shift_;
};

// Receiver in the plane z = 0 facing +z: a quad or a triangle of size ~`size`.
inline std::vector<Vec3> floor_element(RandomGeometry& rg, double size) {
  const double w = size * rg.uniform(0.2, 1);
  std::vector<Vec3> r{{0, 0, 0}, {size, 0, 0}, {size, w, 0}, {0, w, 0}};
  if (rg.chance(0.3)) r = {{0, 0, 0}, {size, 0, 0}, {size * rg.uniform(0, 1), w, 0}};
  return r;
}

// A random unit normal at `from` whose front half-space contains `to`.
inline Vec3 normal_facing(RandomGeometry& rg, const Vec3& from, const Vec3& to) {
  const Vec3 n = rg.unit_vector();
  return dot(n, to - from) < 0 ? -n : n;
}

inline PairCase random_pair(RandomGeometry& rg, int index) {
  PairCase c;
  const double size = rg.log_uniform(0.01, 1);
  const int kind = index % kPairKinds;
  c.receiver = floor_element(rg, size);
  const Vec3 centre{size / 2, size / 4, 0};
  switch (kind) {
    case 0: {  // anywhere in front, any orientation facing the receiver more or less
      c.kind = "general";
      const double dist = size * rg.log_uniform(0.05, 20);
      Vec3 dir = rg.unit_vector();
      if (dir.z < 0) dir.z = -dir.z;
      const Vec3 at = centre + dir * dist;
      c.emitter = rg.convex_polygon(at, normal_facing(rg, at, centre), rg.integer(3, 5),
                                    size * rg.log_uniform(0.05, 5), rg.uniform(0.1, 1));
      break;
    }
    case 1:    // hinged on the receiver's edge x = 0, at a random dihedral angle
    case 2: {  // the same with a small gap: near contact
      c.kind = kind == 1 ? "shared_edge" : "near_contact";
      const double phi = rg.uniform(0.05, 3.09);
      const Vec3 u{std::cos(phi), 0, std::sin(phi)};
      const double w = c.receiver.back().y;
      const double y0 = rg.chance(0.5) ? 0 : rg.uniform(-0.5, 0.5) * w;
      const double y1 = rg.chance(0.5) ? w : y0 + w * rg.uniform(0.2, 1.5);
      const double h = size * rg.log_uniform(0.1, 5);
      Vec3 gap;
      if (kind == 2) gap = Vec3{-0.7 * std::sin(phi), 0, 0.7} * (size * rg.log_uniform(1e-7, 1e-2));
      c.emitter = {Vec3{0, y0, 0} + gap, Vec3{0, y1, 0} + gap, Vec3{0, y1, 0} + u * h + gap,
                   Vec3{0, y0, 0} + u * h + gap};
      if (kind == 1 && c.receiver.size() == 3) {
        // A triangle's edge x = 0 runs from (0, 0) to its apex only when the apex is at x = 0.
        c.receiver[2].x = 0;
      }
      break;
    }
    case 3: {  // crossing the receiver's plane
      c.kind = "partly_behind";
      const Vec3 at = centre + Vec3{rg.uniform(-1, 1), rg.uniform(-1, 1), rg.uniform(-0.3, 0.5)} *
                                   (size * rg.log_uniform(0.5, 4));
      c.emitter = rg.convex_polygon(at, normal_facing(rg, at, centre), rg.integer(3, 5),
                                    size * rg.log_uniform(0.3, 3), rg.uniform(0.2, 1));
      break;
    }
    case 4: {  // parallel, facing down at the receiver, from far to very near
      c.kind = "parallel";
      const double h = size * rg.log_uniform(1e-3, 10);
      const Vec3 at = centre + Vec3{rg.uniform(-1, 1), rg.uniform(-1, 1), 0} * size + Vec3{0, 0, h};
      c.emitter = rg.convex_polygon(at, {0, 0, -1}, rg.integer(3, 5),
                                    size * rg.log_uniform(0.05, 5), rg.uniform(0.1, 1));
      break;
    }
    case 6: {  // a receiver small against its distance, as after refinement: concavity matters
      c.kind = "small_receiver";
      const double dist = size * rg.log_uniform(2, 100);
      Vec3 dir = rg.unit_vector();
      if (dir.z < 0.05) dir.z = 0.05 + rg.uniform(0, 0.95);
      dir = dir / norm(dir);
      const Vec3 at = centre + dir * dist;
      c.emitter = rg.convex_polygon(at, normal_facing(rg, at, centre), rg.integer(3, 5),
                                    dist * rg.log_uniform(0.1, 3), rg.uniform(0.1, 1));
      break;
    }
    case 7: {  // an emitter passing through the receiver: F jumps where they meet
      c.kind = "piercing";
      const Vec3 at =
          centre + Vec3{rg.uniform(-0.3, 0.3), rg.uniform(-0.2, 0.2), rg.uniform(-0.2, 0.2)} * size;
      c.emitter = rg.convex_polygon(at, rg.unit_vector(), rg.integer(3, 5),
                                    size * rg.log_uniform(0.3, 2), rg.uniform(0.3, 1));
      break;
    }
    default: {  // a small emitter close to the receiver, tilted: strongly curved F
      c.kind = "close_small";
      const double h = size * rg.log_uniform(0.01, 0.5);
      const Vec3 at =
          centre + Vec3{rg.uniform(-0.7, 0.7), rg.uniform(-0.7, 0.7), 0} * size + Vec3{0, 0, h};
      Vec3 n = rg.unit_vector();
      if (n.z > -0.2) n.z = -0.2 - rg.uniform(0, 0.8);
      n = n / norm(n);
      c.emitter = rg.convex_polygon(at, n, rg.integer(3, 5), h * rg.log_uniform(0.1, 1),
                                    rg.uniform(0.2, 1));
      break;
    }
  }
  const RigidMotion motion(rg);
  for (Vec3& v : c.receiver) v = motion(v);
  for (Vec3& v : c.emitter) v = motion(v);
  return c;
}

}  // namespace luxbound::testing
