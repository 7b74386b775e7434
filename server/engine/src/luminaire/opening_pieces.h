// The pieces an AREA luminaire's opening is subdivided into for bounding its light: each
// with its exact share of the opening's area, a convex polygon covering it and one inside
// it (the same polygon for rectangles; for a disk's sectors, tangent and chord polygons).
#pragma once

#include <vector>

#include "luxbound/scene.h"
#include "luxbound/vec3.h"

namespace luxbound {

// The opening's plane: centre, `along` the length (c0's part perpendicular to aim), `across`
// = aim x along, so that counter-clockwise in (along, across) faces aim, the emitting side.
struct OpeningFrame {
  Vec3 centre, along, across, normal;
  double length = 0, width = 0, area = 0;
  bool disk = false;
};
OpeningFrame opening_frame(const Luminaire& l);

struct OpeningPiece {
  // Rectangles: [s0, s1] along x [t0, t1] across, m from the centre. Disks: radius [s0, s1]
  // (m) x angle [t0, t1] (radians from `along`); the whole disk is s1 = radius, t1 = 2 pi.
  double s0 = 0, s1 = 0, t0 = 0, t1 = 0;
  double weight = 0;        // the piece's area over the opening's
  std::vector<Vec3> cover;  // convex, contains the piece, counter-clockwise about normal
  std::vector<Vec3> inner;  // convex, inside the piece; empty when too thin for one
  Vec3 centre;              // a point of the piece, for estimates
  double diameter = 0;      // of `cover`
};

// The whole opening as one piece.
OpeningPiece whole_opening(const OpeningFrame& f);
// Two pieces (sixteen sectors for the whole disk) that cover `p` exactly, their weights adding to
// its.
std::vector<OpeningPiece> split_piece(const OpeningFrame& f, const OpeningPiece& p);

}  // namespace luxbound
