// A convex polygon from literal vertices, failing the test (not crashing) if they are invalid.
#pragma once

#include <gtest/gtest.h>

#include <vector>

#include "luxbound/polygon.h"

namespace luxbound::testing {

inline ConvexPolygon polygon(const std::vector<Vec3>& v) {
  auto p = make_convex_polygon(v);
  EXPECT_TRUE(p.ok()) << p.status();
  return p.ok() ? *p : ConvexPolygon{};
}

}  // namespace luxbound::testing
