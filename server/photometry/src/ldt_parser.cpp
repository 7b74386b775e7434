// EULUMDAT: one field per line up to the lamp sets, then the direct ratios, the C and gamma
// angles and the intensities (cd/klm) of the planes the symmetry indicator keeps. A comma is a
// decimal point.
#include <memory>

#include "absl/strings/str_cat.h"
#include "luxbound/photometry/photometry.h"
#include "src/luminous_opening.h"
#include "src/number_tokens.h"
#include "src/symmetry_expansion.h"

namespace luxbound::photometry {

absl::StatusOr<Photometry> parse_ldt(std::string_view text) {
  if (text.size() > kMaxFileBytes) {
    return absl::InvalidArgumentError(absl::StrCat(
        "the file has ", text.size(), " bytes, more than the limit of ", kMaxFileBytes));
  }
  const std::vector<std::string_view> lines = split_lines(text);
  auto field = [&](int line) -> absl::StatusOr<std::string_view> {
    if (line > static_cast<int>(lines.size()))
      return line_error(static_cast<int>(lines.size()),
                        absl::StrCat("the file ends before line ", line));
    return strip(lines[line - 1]);
  };
  auto integer = [&](int line, const std::string& name, int lo, int hi) -> absl::StatusOr<int> {
    const auto f = field(line);
    if (!f.ok()) return f.status();
    return parse_integer(*f, line, name, lo, hi, true);
  };
  auto number = [&](int line, const std::string& name) -> absl::StatusOr<double> {
    const auto f = field(line);
    if (!f.ok()) return f.status();
    return parse_number(*f, line, name, true);
  };
  Photometry p;
  p.format = "EULUMDAT";
  const auto ityp = integer(2, "Ityp", 0, 3);
  if (!ityp.ok()) return ityp.status();
  const auto isym = integer(3, "Isym", 0, 4);
  if (!isym.ok()) return isym.status();
  const auto mc = integer(4, "Mc (number of C-planes)", 1, kMaxAngles);
  if (!mc.ok()) return mc.status();
  const auto ng = integer(6, "Ng (intensities per C-plane)", 2, kMaxAngles);
  if (!ng.ok()) return ng.status();
  if ((*isym == 2 || *isym == 3) && *mc % 2 != 0)
    return line_error(4, absl::StrCat("Mc: ", *mc, " must be even for Isym ", *isym));
  if (*isym == 4 && *mc % 4 != 0)
    return line_error(4, absl::StrCat("Mc: ", *mc, " must be a multiple of 4 for Isym 4"));
  if (const auto name = field(9); name.ok()) p.name = std::string(*name);
  double mm[9];
  const char* names[9] = {
      "luminaire length",         "luminaire width",           "luminaire height",
      "luminous area length",     "luminous area width",       "luminous area height C0",
      "luminous area height C90", "luminous area height C180", "luminous area height C270"};
  for (int i = 0; i < 9; ++i) {
    const auto v = number(13 + i, names[i]);
    if (!v.ok()) return v.status();
    if (*v < 0) return line_error(13 + i, absl::StrCat(names[i], ": ", *v, " is negative"));
    mm[i] = *v;
  }
  p.opening =
      classify_ldt_opening(mm[3] / 1000, mm[4] / 1000, (mm[5] + mm[6] + mm[7] + mm[8]) / 4000);
  for (int line : {22, 23, 25}) {
    const auto v = number(line, line == 22 ? "DFF" : line == 23 ? "LORL" : "tilt");
    if (!v.ok()) return v.status();
  }
  const auto conversion = number(24, "conversion factor");
  if (!conversion.ok()) return conversion.status();
  if (!(*conversion > 0))
    return line_error(24, absl::StrCat("conversion factor: ", *conversion, " must be > 0"));
  const auto sets = integer(26, "number of lamp sets", 1, 20);
  if (!sets.ok()) return sets.status();
  // The first lamp set is the one the intensities are scaled by (cd/klm of its flux).
  const auto lamps = integer(27, "number of lamps (set 1)", -100000, 100000);
  if (!lamps.ok()) return lamps.status();
  const auto flux = number(29, "total luminous flux of lamps (set 1)");
  if (!flux.ok()) return flux.status();
  if (!(*flux > 0))
    return line_error(
        29, absl::StrCat("total luminous flux of lamps (set 1): ", *flux, " must be > 0"));
  const size_t rest = static_cast<size_t>(26 + 6 * *sets);
  if (rest > lines.size())
    return line_error(static_cast<int>(lines.size()), "the file ends inside the lamp sets");
  TokenReader in(tokenize(lines, rest, false), static_cast<int>(lines.size()), true);
  for (int k = 0; k < 10; ++k) {
    const auto dr = in.number(absl::StrCat("direct ratio ", k + 1));
    if (!dr.ok()) return dr.status();
  }
  const auto c = in.ascending(*mc, "C angles", 0, 360);
  if (!c.ok()) return c.status();
  const int c_line = in.last_line();
  const auto g = in.ascending(*ng, "gamma angles", 0, 180);
  if (!g.ok()) return g.status();
  // The stored planes: all, C0, C0-C180, C90-C270, C0-C90.
  size_t first = 0, count = static_cast<size_t>(*mc);
  if (*isym == 1) count = 1;
  if (*isym == 2) count = *mc / 2 + 1;
  if (*isym == 3) first = *mc / 4, count = *mc / 2 + 1;
  if (*isym == 4) count = *mc / 4 + 1;
  if (first + count > static_cast<size_t>(*mc))
    return line_error(c_line, absl::StrCat("Mc: ", *mc, " C-planes are too few for Isym ", *isym));
  auto values = in.nonnegative(static_cast<int>(count) * *ng, "luminous intensities");
  if (!values.ok()) return values.status();
  if (!in.done())
    return line_error(in.line(), absl::StrCat("unexpected data after the ", count * *ng,
                                              " luminous intensities"));
  const double scale = *conversion * *flux / 1000;  // cd/klm -> cd
  PlaneTable t;
  for (size_t k = 0; k < count; ++k) {
    t.azimuths.push_back(*isym == 1 ? 0.0 : (*c)[first + k]);
    std::vector<double> plane(values->begin() + static_cast<ptrdiff_t>(k) * *ng,
                              values->begin() + static_cast<ptrdiff_t>(k + 1) * *ng);
    for (double& v : plane) v *= scale;
    t.planes.push_back(std::move(plane));
  }
  const double expect_last = *isym == 2 ? 180 : *isym == 3 ? 270 : *isym == 4 ? 90 : -1;
  if (expect_last >= 0 && t.azimuths.back() != expect_last) {
    return line_error(c_line,
                      absl::StrCat("C angles: Isym ", *isym, " keeps planes up to C", expect_last,
                                   ", but plane ", first + count, " is C", t.azimuths.back()));
  }
  if (*isym == 0 && t.azimuths.front() != 0)
    return line_error(c_line, "C angles: the first C-plane must be C0");
  auto full = expand_type_c(std::move(t), c_line);
  if (!full.ok()) return full.status();
  p.rated_lamp_flux_lm = *lamps > 0 ? *flux : 0;
  p.distribution = std::make_shared<const IntensityDistribution>(
      PhotometricType::kC, std::move(full->azimuths), *g, std::move(full->planes));
  return p;
}

}  // namespace luxbound::photometry
