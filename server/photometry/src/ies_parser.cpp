// IES LM-63 (1986, 1991, 1995, 2002, 2019): keyword lines, TILT, then whitespace- or
// comma-separated numbers that may span lines.
#include <algorithm>
#include <memory>

#include "absl/strings/str_cat.h"
#include "luxbound/photometry/photometry.h"
#include "src/luminous_opening.h"
#include "src/number_tokens.h"
#include "src/symmetry_expansion.h"

namespace luxbound::photometry {
namespace {

constexpr double kFoot = 0.3048;

// The version from the first line; LM-63-1986 files have no such line.
std::string version_of(std::string_view first_line) {
  const std::string_view s = strip(first_line);
  if (s.starts_with("IESNA91")) return "LM-63-1991";
  for (const char* v : {"IESNA:LM-63-1995", "IESNA:LM-63-2002", "IES:LM-63-2019",
                        "IESNA:LM-63-2019", "ANSI/IES:LM-63-2019"}) {
    if (s.starts_with(v)) return std::string(s.substr(s.find("LM-63")));
  }
  return "LM-63-1986";
}

}  // namespace

absl::StatusOr<Photometry> parse_ies(std::string_view text) {
  if (text.size() > kMaxFileBytes) {
    return absl::InvalidArgumentError(absl::StrCat(
        "the file has ", text.size(), " bytes, more than the limit of ", kMaxFileBytes));
  }
  const std::vector<std::string_view> lines = split_lines(text);
  if (lines.empty()) return line_error(1, "the file is empty");
  Photometry p;
  const std::string version = version_of(lines[0]);
  p.format = "IES " + version.substr(0, std::min<size_t>(version.size(), 10));
  // Keyword lines (free text in 1986) up to TILT=.
  size_t tilt_line = 0;
  for (; tilt_line < lines.size(); ++tilt_line) {
    const std::string_view s = strip(lines[tilt_line]);
    if (s.starts_with("TILT")) break;
    for (const char* key : {"[LUMINAIRE]", "[LUMCAT]"}) {
      if (p.name.empty() && s.starts_with(key))
        p.name = std::string(strip(s.substr(std::string_view(key).size())));
    }
  }
  if (tilt_line == lines.size()) {
    return line_error(static_cast<int>(lines.size()),
                      "no TILT= line (the photometric data "
                      "starts after one)");
  }
  const int tilt_no = static_cast<int>(tilt_line + 1);
  std::string_view tilt = strip(lines[tilt_line]);
  tilt.remove_prefix(4);
  tilt = strip(tilt);
  if (!tilt.starts_with("=")) return line_error(tilt_no, "TILT: expected TILT=");
  tilt.remove_prefix(1);
  tilt = strip(tilt);
  TokenReader in(tokenize(lines, tilt_line + 1, true), static_cast<int>(lines.size()));
  if (tilt == "INCLUDE") {
    const auto geometry = in.integer("TILT lamp-to-luminaire geometry", 1, 3);
    if (!geometry.ok()) return geometry.status();
    p.tilt_geometry = *geometry;
    const auto n = in.integer("TILT number of angles", 1, kMaxAngles);
    if (!n.ok()) return n.status();
    auto angles = in.ascending(*n, "TILT angles", 0, 180);
    if (!angles.ok()) return angles.status();
    auto factors = in.nonnegative(*n, "TILT multiplying factors");
    if (!factors.ok()) return factors.status();
    p.tilt_angles = std::move(*angles);
    p.tilt_factors = std::move(*factors);
  } else if (tilt != "NONE") {
    return line_error(tilt_no, absl::StrCat("TILT=", std::string(tilt.substr(0, 60)),
                                            ": a TILT file is not supported (inline it with "
                                            "TILT=INCLUDE)"));
  }
  const auto lamps = in.integer("number of lamps", 1, 1000000);
  if (!lamps.ok()) return lamps.status();
  const auto lumens = in.number("lumens per lamp");
  if (!lumens.ok()) return lumens.status();
  const int lumens_line = in.last_line();
  if (!(*lumens > 0 || *lumens == -1))
    return line_error(lumens_line, absl::StrCat("lumens per lamp: ", *lumens,
                                                " must be > 0, or -1 for absolute photometry"));
  const auto multiplier = in.number("candela multiplier");
  if (!multiplier.ok()) return multiplier.status();
  if (!(*multiplier > 0))
    return line_error(in.last_line(),
                      absl::StrCat("candela multiplier: ", *multiplier, " must be > 0"));
  const auto n_vertical = in.integer("number of vertical angles", 2, kMaxAngles);
  if (!n_vertical.ok()) return n_vertical.status();
  const auto n_horizontal = in.integer("number of horizontal angles", 1, kMaxAngles);
  if (!n_horizontal.ok()) return n_horizontal.status();
  if (static_cast<int64_t>(*n_vertical) * *n_horizontal > kMaxValues) {
    return line_error(in.last_line(),
                      absl::StrCat(*n_vertical, " x ", *n_horizontal,
                                   " candela values: more than the limit of ", kMaxValues));
  }
  const int type_line = in.line();
  const auto type = in.integer("photometric type", 1, 3);
  if (!type.ok()) return type.status();
  if (*type == 3) {
    return line_error(type_line,
                      "photometric type: 3 (type A) is not supported (types C and B are)");
  }
  const auto units = in.integer("units type", 1, 2);
  if (!units.ok()) return units.status();
  const double unit = *units == 1 ? kFoot : 1.0;
  double dims[3];
  for (int i = 0; i < 3; ++i) {
    const auto d = in.number(i == 0 ? "width" : i == 1 ? "length" : "height");
    if (!d.ok()) return d.status();
    dims[i] = *d * unit;
  }
  p.opening = classify_ies_opening(dims[0], dims[1], dims[2]);
  const auto ballast = in.number("ballast factor");
  if (!ballast.ok()) return ballast.status();
  if (!(*ballast > 0))
    return line_error(in.last_line(), absl::StrCat("ballast factor: ", *ballast, " must be > 0"));
  // 1991 and 1995 call this the ballast-lamp photometric factor; later versions use it for
  // "future use" (2002) or the file generation type (2019): not a factor.
  const auto second = in.number(version == "LM-63-2019" ? "file generation type"
                                                        : "ballast-lamp photometric factor");
  if (!second.ok()) return second.status();
  double factor = *multiplier * *ballast;
  if (version == "LM-63-1991" || version == "LM-63-1995") {
    if (!(*second > 0))
      return line_error(in.last_line(),
                        absl::StrCat("ballast-lamp photometric factor: ", *second, " must be > 0"));
    factor *= *second;
  }
  const auto watts = in.number("input watts");
  if (!watts.ok()) return watts.status();
  const bool type_c = *type == 1;
  auto vertical = type_c ? in.ascending(*n_vertical, "vertical angles", 0, 180)
                         : in.ascending(*n_vertical, "vertical angles", -90, 90);
  if (!vertical.ok()) return vertical.status();
  const int horizontal_line = in.line();
  auto horizontal = type_c ? in.ascending(*n_horizontal, "horizontal angles", 0, 360)
                           : in.ascending(*n_horizontal, "horizontal angles", -180, 180);
  if (!horizontal.ok()) return horizontal.status();
  auto values = in.nonnegative(*n_vertical * *n_horizontal, "candela values");
  if (!values.ok()) return values.status();
  if (!in.done()) {
    return line_error(in.line(), absl::StrCat("unexpected data after the ",
                                              *n_vertical * *n_horizontal, " candela values"));
  }
  PlaneTable t;
  t.azimuths = std::move(*horizontal);
  for (int h = 0; h < *n_horizontal; ++h) {
    std::vector<double> plane(values->begin() + static_cast<ptrdiff_t>(h) * *n_vertical,
                              values->begin() + static_cast<ptrdiff_t>(h + 1) * *n_vertical);
    for (double& v : plane) v *= factor;
    t.planes.push_back(std::move(plane));
  }
  std::vector<double> polars = std::move(*vertical);
  auto full = type_c ? expand_type_c(std::move(t), horizontal_line)
                     : expand_type_b(std::move(t), polars, horizontal_line);
  if (!full.ok()) return full.status();
  p.rated_lamp_flux_lm = *lumens > 0 ? *lamps * *lumens : 0;
  p.distribution = std::make_shared<const IntensityDistribution>(
      type_c ? PhotometricType::kC : PhotometricType::kB, std::move(full->azimuths),
      std::move(polars), std::move(full->planes));
  return p;
}

}  // namespace luxbound::photometry
