#include "src/symmetry_expansion.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "src/number_tokens.h"

namespace luxbound::photometry {
namespace {

// Appends the mirror image of the planes about `axis`, from the one before the last down
// (angles 2 axis - a).
void mirror_after(PlaneTable& t, double axis) {
  for (size_t k = t.azimuths.size() - 1; k-- > 0;) {
    t.azimuths.push_back(2 * axis - t.azimuths[k]);
    t.planes.push_back(t.planes[k]);
  }
}

// The table's plane at azimuth `a` (inside its extent), interpolated.
std::vector<double> plane_at(const PlaneTable& t, double a) {
  const auto it = std::upper_bound(t.azimuths.begin(), t.azimuths.end(), a);
  const size_t i = std::clamp<size_t>(static_cast<size_t>(it - t.azimuths.begin()), 1,
                                      t.azimuths.size() - 1) - 1;
  const double s = (a - t.azimuths[i]) / (t.azimuths[i + 1] - t.azimuths[i]);
  std::vector<double> out(t.planes[i].size());
  for (size_t p = 0; p < out.size(); ++p)
    out[p] = t.planes[i][p] + s * (t.planes[i + 1][p] - t.planes[i][p]);
  return out;
}

}  // namespace

absl::StatusOr<PlaneTable> expand_type_c(PlaneTable t, int line) {
  const double first = t.azimuths.front(), last = t.azimuths.back();
  if (t.azimuths.size() == 1) {
    if (first != 0) {
      return line_error(line, absl::StrCat("horizontal angles: a single plane must be at 0, not ",
                                           first));
    }
    return t;
  }
  if (first == 0 && last == 90) {
    mirror_after(t, 90);
    mirror_after(t, 180);
  } else if (first == 0 && last == 180) {
    mirror_after(t, 180);
  } else if (first == 90 && last == 270) {
    mirror_after(t, 270);  // C -> 540 - C: up to 450, i.e. 90 again
    // Rotate to [0, 360]: the planes at or past 360 come first, shifted down.
    PlaneTable r;
    const std::vector<double> at_zero = plane_at(t, 360);
    r.azimuths.push_back(0);
    r.planes.push_back(at_zero);
    for (size_t k = 0; k < t.azimuths.size(); ++k) {
      if (t.azimuths[k] > 360) {
        r.azimuths.push_back(t.azimuths[k] - 360);
        r.planes.push_back(t.planes[k]);
      }
    }
    for (size_t k = 0; k < t.azimuths.size(); ++k) {
      if (t.azimuths[k] < 360 && t.azimuths[k] > r.azimuths.back()) {
        r.azimuths.push_back(t.azimuths[k]);
        r.planes.push_back(t.planes[k]);
      }
    }
    r.azimuths.push_back(360);
    r.planes.push_back(at_zero);
    return r;
  } else if (first == 0 && last > 180 && last <= 360) {
    if (last < 360) {
      t.azimuths.push_back(360);
      t.planes.push_back(t.planes.front());
    }
  } else {
    return line_error(line, absl::StrCat("horizontal angles: type C needs 0, 0-90, 0-180, 90-270 "
                                         "or 0 to more than 180 (up to 360), not ",
                                         first, "-", last));
  }
  return t;
}

absl::StatusOr<PlaneTable> expand_type_b(PlaneTable t, std::vector<double>& polars, int line) {
  const double first = t.azimuths.front(), last = t.azimuths.back();
  if (t.azimuths.size() < 2 || first > 0 || last <= 0 || first < -180 || last > 180) {
    return line_error(line, absl::StrCat("horizontal angles: type B needs at least two, from 0 "
                                         "or below to above 0, within [-180, 180], not ",
                                         first, "-", last));
  }
  if (polars.front() < -90 || polars.back() > 90 || polars.front() > 0) {
    return line_error(line, absl::StrCat("vertical angles: type B needs them from 0 or below, "
                                         "within [-90, 90], not ",
                                         polars.front(), "-", polars.back()));
  }
  if (first == 0) {  // H -> -H
    PlaneTable m;
    for (size_t k = t.azimuths.size(); k-- > 1;) {
      m.azimuths.push_back(-t.azimuths[k]);
      m.planes.push_back(t.planes[k]);
    }
    m.azimuths.insert(m.azimuths.end(), t.azimuths.begin(), t.azimuths.end());
    m.planes.insert(m.planes.end(), t.planes.begin(), t.planes.end());
    t = std::move(m);
  }
  if (polars.front() == 0 && polars.size() > 1) {  // V -> -V
    std::vector<double> p;
    for (size_t k = polars.size(); k-- > 1;) p.push_back(-polars[k]);
    p.insert(p.end(), polars.begin(), polars.end());
    for (auto& plane : t.planes) {
      std::vector<double> v;
      for (size_t k = plane.size(); k-- > 1;) v.push_back(plane[k]);
      v.insert(v.end(), plane.begin(), plane.end());
      plane = std::move(v);
    }
    polars = std::move(p);
  }
  return t;
}

}  // namespace luxbound::photometry
