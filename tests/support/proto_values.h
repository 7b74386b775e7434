// luxbound.v1 values for building messages in tests.
#pragma once

#include "luxbound/v1/scene.pb.h"

namespace luxbound::testing {

inline v1::Vec3 proto_vec3(double x, double y, double z) {
  v1::Vec3 v;
  v.set_x(x);
  v.set_y(y);
  v.set_z(z);
  return v;
}

inline v1::Range proto_range(double lower, double upper, double estimate) {
  v1::Range r;
  r.set_lower(lower);
  r.set_upper(upper);
  r.set_estimate(estimate);
  return r;
}

}  // namespace luxbound::testing
