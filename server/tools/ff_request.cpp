#include "ff_request.h"

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"

namespace luxbound::ff {
namespace {

using nlohmann::json;

// (const char*, not std::string_view: this absl's StrCat/StrJoin take only absl::string_view.)
constexpr std::array<const char*, 5> kKeys = {"emitter", "receiver", "points", "normal", "method"};
constexpr std::array<BoundMethod, 5> kMethods = {BoundMethod::kExhaustive, BoundMethod::kLinear,
                                                 BoundMethod::kCertified, BoundMethod::kSimple,
                                                 BoundMethod::kLischinski};

absl::Status field_error(const std::string& path, const std::string& message) {
  return absl::InvalidArgumentError(absl::StrCat(path, ": ", message));
}

// "got string", "got an array of 2", ... for the tail of a type error.
std::string got(const json& j) {
  if (j.is_array()) return absl::StrCat("got an array of ", j.size());
  return absl::StrCat("got ", j.type_name());
}

// A JSON string literal for `s`, for quoting user-supplied keys and names in messages.
std::string quoted(const std::string& s) {
  return json(s).dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string index_path(const std::string& path, std::size_t i) {
  return absl::StrCat(path, "[", i, "]");
}

absl::StatusOr<double> parse_number(const json& j, const std::string& path) {
  if (!j.is_number()) return field_error(path, absl::StrCat("not a number (", got(j), ")"));
  const double v = j.get<double>();
  if (!std::isfinite(v)) return field_error(path, "not a finite number");
  return v;
}

absl::StatusOr<Vec3> parse_vec3(const json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 3) {
    return field_error(path, absl::StrCat("expected 3 numbers, ", got(j)));
  }
  std::array<double, 3> c{};
  for (std::size_t i = 0; i < 3; ++i) {
    absl::StatusOr<double> v = parse_number(j[i], index_path(path, i));
    if (!v.ok()) return v.status();
    c[i] = *v;
  }
  return Vec3{c[0], c[1], c[2]};
}

// An array of 3-vectors with at most `max_count` elements (checked before any is parsed).
absl::StatusOr<std::vector<Vec3>> parse_vec3_array(const json& j, const std::string& path,
                                                   const std::string& items,
                                                   std::size_t max_count) {
  if (!j.is_array()) {
    return field_error(path, absl::StrCat("expected an array of ", items, ", ", got(j)));
  }
  if (j.size() > max_count) {
    return field_error(path,
                       absl::StrCat("has ", j.size(), " ", items, ", the limit is ", max_count));
  }
  std::vector<Vec3> out;
  out.reserve(j.size());
  for (std::size_t i = 0; i < j.size(); ++i) {
    absl::StatusOr<Vec3> v = parse_vec3(j[i], index_path(path, i));
    if (!v.ok()) return v.status();
    out.push_back(*v);
  }
  return out;
}

absl::StatusOr<ConvexPolygon> parse_emitter(const json& j) {
  // Any vertex count: make_convex_polygon reports too few or too many in its own words.
  absl::StatusOr<std::vector<Vec3>> v =
      parse_vec3_array(j, "emitter", "vertices", std::numeric_limits<std::size_t>::max());
  if (!v.ok()) return v.status();
  return make_convex_polygon(*v, "emitter");
}

absl::StatusOr<ConvexPolygon> parse_receiver(const json& j) {
  if (j.is_array() && j.size() != 3 && j.size() != 4) {
    return field_error("receiver", absl::StrCat("has ", j.size(),
                                                " vertices, needs 3 (a triangle) or 4 (a quad)"));
  }
  absl::StatusOr<std::vector<Vec3>> v = parse_vec3_array(j, "receiver", "vertices", 4);
  if (!v.ok()) return v.status();
  return make_convex_polygon(*v, "receiver");
}

absl::StatusOr<Vec3> parse_normal(const json& j) {
  absl::StatusOr<Vec3> n = parse_vec3(j, "normal");
  if (!n.ok()) return n.status();
  // Scale first so that neither tiny nor huge components under- or overflow the length.
  const double scale = max_abs(*n);
  if (!(scale > 0)) return field_error("normal", "has zero length");
  const Vec3 scaled = *n / scale;
  return scaled / norm(scaled);
}

std::string method_names() {
  std::vector<std::string> names;
  for (BoundMethod m : kMethods) names.emplace_back(to_string(m));
  return absl::StrJoin(names, ", ");
}

absl::StatusOr<BoundMethod> parse_method(const json& j) {
  if (!j.is_string()) return field_error("method", absl::StrCat("expected a string, ", got(j)));
  const std::string& name = j.get_ref<const std::string&>();
  std::optional<BoundMethod> m = parse_bound_method(name);
  if (!m) {
    return field_error("method", absl::StrCat("unknown method ", quoted(name), " (expected one of ",
                                              method_names(), ")"));
  }
  return *m;
}

}  // namespace

absl::StatusOr<FfRequest> parse_request(const json& line) {
  if (!line.is_object()) {
    return absl::InvalidArgumentError(absl::StrCat("line: expected a JSON object, ", got(line)));
  }
  for (const auto& item : line.items()) {
    bool known = false;
    for (const char* k : kKeys) known = known || item.key() == k;
    if (!known) {
      return absl::InvalidArgumentError(absl::StrCat(
          "unknown key ", quoted(item.key()), " (the keys are ", absl::StrJoin(kKeys, ", "), ")"));
    }
  }

  FfRequest req;
  const auto emitter = line.find("emitter");
  if (emitter == line.end()) return field_error("emitter", "missing (it is required)");
  absl::StatusOr<ConvexPolygon> e = parse_emitter(*emitter);
  if (!e.ok()) return e.status();
  req.emitter = *std::move(e);

  if (const auto it = line.find("receiver"); it != line.end()) {
    absl::StatusOr<ConvexPolygon> r = parse_receiver(*it);
    if (!r.ok()) return r.status();
    req.receiver = *std::move(r);
  }
  if (const auto it = line.find("points"); it != line.end()) {
    absl::StatusOr<std::vector<Vec3>> p =
        parse_vec3_array(*it, "points", "points", kMaxPointsPerLine);
    if (!p.ok()) return p.status();
    req.points = *std::move(p);
  }
  if (const auto it = line.find("normal"); it != line.end()) {
    absl::StatusOr<Vec3> n = parse_normal(*it);
    if (!n.ok()) return n.status();
    req.normal = *n;
  } else if (req.receiver) {
    req.normal = req.receiver->normal;
  } else if (!req.points.empty()) {
    return field_error("normal", "missing: it is required for points when there is no receiver");
  }
  if (const auto it = line.find("method"); it != line.end()) {
    absl::StatusOr<BoundMethod> m = parse_method(*it);
    if (!m.ok()) return m.status();
    req.method = *m;
  }
  return req;
}

}  // namespace luxbound::ff
