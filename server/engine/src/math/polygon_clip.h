// Clipping a convex polygon to the open half-space {y : dot(n, y) > offset} (one
// Sutherland-Hodgman pass), shared by the kernel's horizon clip and the bounds.
#pragma once

#include <array>
#include <cstddef>
#include <span>

#include "luxbound/polygon.h"
#include "luxbound/vec3.h"

namespace luxbound {

// Vertex storage for the hot paths, left uninitialised: zeroing 33 vertices on every
// form-factor evaluation cost 10% of it. Elements are only read after being assigned.
template <class T>
struct VertexBuffer {
  union {
    Vec3T<T> v[kMaxPolygonVertices + 1];
  };
  VertexBuffer() {}
  std::span<Vec3T<T>> all() { return {v, kMaxPolygonVertices + 1}; }
  std::span<const Vec3T<T>> first(size_t n) const { return {v, n}; }
};

struct ClipResult {
  size_t size = 0;     // vertices written to the output
  int clip_edge = -1;  // output edge (i, i+1) lying on the clipping plane, if a cut happened
  bool cut = false;    // some input vertex was strictly outside
};

// `in` holds at most kMaxPolygonVertices vertices, `out` in.size() + 1. Vertices on the plane count
// as outside, so the result never has a vertex strictly behind it; a polygon merely touching it is
// "not cut". A convex polygon crosses a plane at most twice; more sign changes mean it lies in the
// plane up to rounding, and then nothing of it is strictly in front.
template <class T>
ClipResult clip_to_half_space(std::span<const Vec3T<T>> in, const Vec3T<T>& n, T offset,
                              std::span<Vec3T<T>> out) {
  ClipResult res;
  const size_t m = in.size();
  std::array<T, kMaxPolygonVertices> h;
  int crossings = 0;
  for (size_t i = 0; i < m; ++i) h[i] = dot(n, in[i]) - offset;
  for (size_t i = 0; i < m; ++i) crossings += (h[i] > 0) != (h[(i + 1) % m] > 0);
  if (crossings > 2) {
    res.cut = true;
    return res;
  }
  for (size_t i = 0; i < m; ++i) {
    const size_t j = (i + 1) % m;
    const bool in_i = h[i] > 0, in_j = h[j] > 0;
    if (in_i) out[res.size++] = in[i];
    if (in_i != in_j) {
      if (in_i) res.clip_edge = static_cast<int>(res.size);  // leaving: next edge on the plane
      out[res.size++] = in[i] + (in[j] - in[i]) * (h[i] / (h[i] - h[j]));
    }
    if (h[i] < 0) res.cut = true;
  }
  if (!res.cut) res.clip_edge = -1;
  return res;
}

}  // namespace luxbound
