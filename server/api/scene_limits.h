// Size limits of a luxbound.v1.Scene, checked by validate_scene. They keep one request's work
// and memory bounded; the proto comments in proto/luxbound/v1/scene.proto quote them.
#pragma once

#include <cstdint>

namespace luxbound::api {

inline constexpr int64_t kMaxSurfaces = 100000;
// Faces in all: polygons plus mesh faces, over every surface.
inline constexpr int64_t kMaxFaces = 1000000;
inline constexpr int64_t kMaxPoints = 1000000;
// Grid points in all: the sum of count_u x count_v over every grid.
inline constexpr int64_t kMaxGridPoints = 1000000;
// Ids of surfaces, points and grids: 1 to this many characters (Unicode code points).
inline constexpr int64_t kMaxIdLength = 128;
// Largest luminous exitance of a surface, lm/m^2. The sun's disk, the brightest source a
// lighting scene could hold, has about 5e9 (pi x its luminance of 1.6e9 cd/m^2); office
// luminaires have 1e3 to 1e5. The bound keeps every computed range finite: illuminance and
// its bounds are exitances times factors far below 1e290, so nothing overflows to Infinity.
inline constexpr double kMaxExitance = 1e12;
inline constexpr int64_t kMaxLuminaires = 10000;
// The photometric files of all luminaires together, bytes (each is at most
// photometry::kMaxFileBytes).
inline constexpr int64_t kMaxPhotometryBytes = int64_t{64} << 20;
// Largest flux override of one luminaire, lm (stadium floodlights have about 2e5).
inline constexpr double kMaxLuminaireFluxLm = 1e9;
// validate_scene and validate_targets list at most this many violations, then one more that
// counts the rest, so that a huge bad scene gets a bounded answer.
inline constexpr int64_t kMaxViolations = 1000;

}  // namespace luxbound::api
