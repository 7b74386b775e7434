// The engine's scene: what a solve needs, in SI units, already validated. Built from the
// API's protobuf Scene by the service or the client (the engine itself has no protobuf).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "luxbound/photometry/intensity_distribution.h"
#include "luxbound/polygon.h"
#include "luxbound/vec3.h"

namespace luxbound {

enum class SurfaceRole {
  kNormal,       // reflects, occludes and receives
  kCalculation,  // a virtual work plane: receives only, neither reflects nor occludes
};

struct Surface {
  std::string id;
  std::vector<ConvexPolygon> polygons;  // each counter-clockwise seen from the front
  double reflectance = 0;               // diffuse, in [0, 1)
  double exitance_lm_per_m2 = 0;        // self-emitted luminous exitance, >= 0 (one-sided)
  SurfaceRole role = SurfaceRole::kNormal;
};

struct CalculationPoint {
  std::string id;
  Vec3 position;  // m
  Vec3 normal;    // unit: the side whose illuminance is asked for
};

// A lighting designer's grid: count_u x count_v points at the centres of the cells of the
// parallelogram origin + s edge_u + t edge_v, s, t in [0, 1], all facing `normal`.
struct CalculationGrid {
  std::string id;
  Vec3 origin, edge_u, edge_v;  // m
  int count_u = 1, count_v = 1;
  Vec3 normal;  // unit
};

enum class LuminaireModel {
  kPoint,  // a point source at the photometric centre
  kArea,   // the luminous opening as a flat emitter of luminance I(w) / (A cos theta_w)
};

// AREA's luminous opening: flat, centred at the photometric centre, perpendicular to aim,
// emitting on aim's side only. `length` runs along c0 (C0-C180), `width` across it
// (C90-C270); a disk has diameter length = width.
struct LuminousArea {
  double length = 0, width = 0;  // m
  bool disk = false;
};

// A photometric luminaire: its intensity distribution (absolute candela, the bilinear model
// of photometry/intensity_distribution.h) placed in the scene. It emits; it neither reflects
// nor occludes.
struct Luminaire {
  std::string id;
  std::shared_ptr<const photometry::IntensityDistribution> distribution;
  Vec3 position;          // the photometric centre, m
  Vec3 aim{0, 0, -1};     // unit: the nadir (gamma = 0; type B: H = V = 0)
  Vec3 c0{1, 0, 0};       // the direction of the C0 plane (type B: of H = 90), not along aim
  double multiplier = 1;  // > 0: scales the distribution (the file's TILT factor included)
  LuminaireModel model = LuminaireModel::kPoint;
  LuminousArea opening;  // used by kArea only
};

struct Scene {
  std::string name;
  std::vector<Surface> surfaces;
  std::vector<CalculationPoint> points;
  std::vector<CalculationGrid> grids;
  std::vector<Luminaire> luminaires;
  // In (0, 1]: scales every luminaire's output (EN 12464-1 maintained values). Surface
  // exitances are not scaled.
  double maintenance_factor = 1;
};

enum class Criterion {
  kHanrahan,           // refine the links carrying most, F_estimate B A (no bounds; baseline)
  kLischinskiSampled,  // sampled F at vertices and centre (not reliable; baseline)
  kSimple,             // U1/U2 + geometric upper bound
  kExhaustive,         // the paper's algorithm
  kExhaustiveLinear,   // with linear bounds
  kCertified,          // conjecture-free bounds
};

// Whether the criterion's ranges are guaranteed bounds (false for the baselines, whose ranges
// are estimates).
inline bool criterion_is_guaranteed(Criterion criterion) {
  return criterion != Criterion::kHanrahan && criterion != Criterion::kLischinskiSampled;
}

// How interreflected light is bounded (MATH.md 6): kConstant keeps per element a radiosity
// range valid at all of its points (first order in element size); kResidual adds a linear
// estimate per element with bounds on its error (second order away from contact and
// penumbrae), and reports the intersection of both, which holds since each does.
enum class Scheme { kConstant, kResidual };

struct Budget {
  int64_t max_elements = 200000;
  int64_t max_links = 5000000;
  double max_seconds = 600;
  int64_t max_memory_bytes = int64_t{4} << 30;
};

// Which answers the user wants, by id. All three empty means: every point and grid, and
// every surface when the scene has neither points nor grids.
struct Outputs {
  std::vector<std::string> surfaces, points, grids;
};

struct Targets {
  std::optional<double> max_width_lux;       // largest allowed width of each range, lux
  std::optional<double> max_relative_width;  // largest allowed width / upper, in (0, 1]
  Criterion criterion = Criterion::kExhaustive;
  Scheme scheme = Scheme::kConstant;
  Budget budget;
  Outputs outputs;
};

}  // namespace luxbound
