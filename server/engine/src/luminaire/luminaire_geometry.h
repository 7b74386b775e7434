// Directions from a luminaire in its photometric angles, and the (azimuth, polar) rectangle
// covering every direction from it to a convex polygon (the element's cone of directions),
// both conservative: what rounding could move is widened, never guessed.
#pragma once

#include <span>

#include "luxbound/photometry/intensity_distribution.h"
#include "luxbound/scene.h"
#include "luxbound/vec3.h"

namespace luxbound {

// The luminaire's polar frame: polar angles are measured from `pole`, azimuths from `u0`
// towards `u90`. Type C: pole = aim (gamma), u0 = C0. Type B: pole = aim x c0's lateral axis
// (V = 90 - polar), u0 = aim (H = 0), u90 = c0 (H = 90).
struct PolarFrame {
  photometry::PhotometricType type;
  Vec3 pole, u0, u90;
};
PolarFrame polar_frame(const Luminaire& l);

// Table coordinates (azimuth, polar of the distribution, degrees) of unit direction `w`.
struct TableAngles {
  double azimuth = 0, polar = 0;
};
TableAngles table_angles(const PolarFrame& f, const Vec3& w);

// A rectangle of table coordinates; full_azimuth when it spans every azimuth.
struct AngleBox {
  double az_lo = 0, az_hi = 0, pol_lo = 0, pol_hi = 0;
  bool full_azimuth = false;
};

// The box of the single direction `w`, widened by rounding (every azimuth near the pole).
AngleBox direction_box(const PolarFrame& f, const Vec3& w);

// Covers every direction from `from` to a point of the convex polygon `vertices` (normal
// `n`), which must not contain `from` in its plane.
AngleBox polygon_box(const PolarFrame& f, const Vec3& from, std::span<const Vec3> vertices,
                     const Vec3& n);

// Covers every direction x - y from a point y of the convex polygon `from` to a point x of
// `to` (a convex polygon or a single point). Every box if the two may meet.
AngleBox difference_box(const PolarFrame& f, std::span<const Vec3> to, std::span<const Vec3> from);

// The distribution's extremes over a box (type B's polar range is mapped to V).
photometry::IntensityRange intensity_over(const photometry::IntensityDistribution& d,
                                          const AngleBox& box);

}  // namespace luxbound
