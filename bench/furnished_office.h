// Furnished open-plan offices of any size, generated the way a CAD export looks (issue 14): a
// k x k array of 3 m x 3 m desk cells, each with a desk (a slab on two panel legs), a chair
// (a seat slab and a back), a low partition and a ceiling panel, in one room with a work-plane
// grid at 0.8 m every 0.5 m. Every cell adds 21 polygons to the room's 6, and with
// mesh_segments = s >= 3 a meshed object: a 0.6 m ball beside the desk (a plant's crown) as a
// UV sphere of s^2 - 2 s triangles (s around, s / 2 from pole to pole; s is rounded up to
// even).
#pragma once

#include "luxbound/v1/scene.pb.h"

namespace luxbound::bench {

luxbound::v1::Scene furnished_office(int cells_per_side, int mesh_segments = 0);

}  // namespace luxbound::bench
