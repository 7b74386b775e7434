#include "ff_evaluate.h"

#include <string>

#include "absl/strings/str_cat.h"
#include "luxbound/form_factor.h"
#include "luxbound/form_factor_bounds.h"

namespace luxbound::ff {
namespace {

using nlohmann::ordered_json;

// Adding +0.0 prints -0.0 (from sign-symmetric sums) as 0.0.
double number(double v) { return v + 0.0; }

ordered_json vec3_json(const Vec3& v) {
  return ordered_json::array({number(v.x), number(v.y), number(v.z)});
}

ordered_json point_json(const PointFormFactor& f) {
  ordered_json hessian = ordered_json::array();
  for (const auto& row : f.hessian.m)
    hessian.push_back(ordered_json::array({number(row[0]), number(row[1]), number(row[2])}));
  ordered_json out = ordered_json::object();
  out["F"] = f.F;
  out["grad"] = vec3_json(f.grad);
  out["hessian"] = std::move(hessian);
  out["singular"] = f.singular;
  return out;
}

ordered_json bounds_json(const FormFactorBounds& b) {
  ordered_json out = ordered_json::object();
  out["min"] = b.min;
  out["max"] = b.max;
  out["linear_error"] = b.linear_error ? ordered_json(*b.linear_error) : ordered_json(nullptr);
  out["path"] = std::string(to_string(b.path));
  out["guaranteed"] = b.guaranteed;
  return out;
}

}  // namespace

absl::StatusOr<ordered_json> evaluate(const FfRequest& request) {
  ordered_json points = ordered_json::array();
  for (const Vec3& x : request.points) {
    // parse_request guarantees a normal whenever there are points.
    points.push_back(
        point_json(point_form_factor(x, *request.normal, request.emitter, Derivatives::kHessian)));
  }
  ordered_json out = ordered_json::object();
  out["points"] = std::move(points);
  if (request.receiver) {
    absl::StatusOr<FormFactorBounds> b =
        form_factor_bounds(*request.receiver, request.emitter, request.method);
    if (!b.ok())
      return absl::Status(b.status().code(), absl::StrCat("bounds: ", b.status().message()));
    out["bounds"] = bounds_json(*b);
  }
  return out;
}

}  // namespace luxbound::ff
