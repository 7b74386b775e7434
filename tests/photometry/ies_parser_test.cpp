#include <cmath>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "luxbound/photometry/photometry.h"

namespace luxbound::photometry {
namespace {

using ::testing::HasSubstr;

struct IesFile {
  std::string header = "IESNA:LM-63-2002";
  std::string tilt = "TILT=NONE";
  double lumens = 1000, multiplier = 1, ballast = 1, second = 1;
  int type = 1, units = 2;
  double width = 0.6, length = 0.6, height = 0;
  std::vector<double> vertical{0, 30, 60, 90}, horizontal{0};
  std::vector<std::vector<double>> candela{{400, 300, 100, 0}};

  std::string text() const {
    std::string s;
    if (!header.empty()) s += header + "\n";
    s += "[TEST] luxbound unit test\n[LUMINAIRE] test panel\n" + tilt + "\n";
    s += absl::StrCat("1 ", lumens, " ", multiplier, " ", vertical.size(), " ", horizontal.size(),
                      " ", type, " ", units, " ", width, " ", length, " ", height, "\n");
    s += absl::StrCat(ballast, " ", second, " 40\n");
    s += absl::StrJoin(vertical, " ") + "\n" + absl::StrJoin(horizontal, " ") + "\n";
    for (const auto& plane : candela) s += absl::StrJoin(plane, " ") + "\n";
    return s;
  }
};

// The file's own planes, folded by the symmetry its horizontal angles state, then
// interpolated: written here independently of the expansion under test.
double folded_reference(const IesFile& f, double c, double g) {
  const double last = f.horizontal.back();
  c = std::fmod(std::fmod(c, 360) + 360, 360);
  if (f.horizontal.size() == 1) c = 0;
  if (last == 90) {
    if (c > 180) c = 360 - c;
    if (c > 90) c = 180 - c;
  } else if (last == 180) {
    if (c > 180) c = 360 - c;
  } else if (f.horizontal.front() == 90) {
    if (c < 90) c = 180 - c;
    if (c > 270) c = 540 - c;
  }
  auto along = [&](const std::vector<double>& plane) {
    if (g < f.vertical.front() || g > f.vertical.back()) return 0.0;
    for (size_t j = 0; j + 1 < f.vertical.size(); ++j) {
      if (g <= f.vertical[j + 1]) {
        const double t = (g - f.vertical[j]) / (f.vertical[j + 1] - f.vertical[j]);
        return (1 - t) * plane[j] + t * plane[j + 1];
      }
    }
    return plane.back();
  };
  if (f.horizontal.size() == 1) return along(f.candela[0]);
  std::vector<double> h = f.horizontal;
  std::vector<std::vector<double>> planes = f.candela;
  if (last < 360 && last > 180) {
    h.push_back(360);
    planes.push_back(planes.front());
  }
  for (size_t i = 0; i + 1 < h.size(); ++i) {
    if (c <= h[i + 1]) {
      const double s = (c - h[i]) / (h[i + 1] - h[i]);
      return (1 - s) * along(planes[i]) + s * along(planes[i + 1]);
    }
  }
  return along(planes.back());
}

void expect_matches_file(const IesFile& f, double scale = 1) {
  const auto p = parse_ies(f.text());
  ASSERT_TRUE(p.ok()) << p.status();
  for (double c = -30; c <= 400; c += 7.3) {
    for (double g = 0; g <= 100; g += 3.7) {
      ASSERT_NEAR(p->distribution->at(c, g), scale * folded_reference(f, c, g), 1e-9)
          << "C " << c << " gamma " << g;
    }
  }
}

TEST(IesParserTest, RotationalSymmetry) {
  IesFile f;
  expect_matches_file(f);
  const auto p = parse_ies(f.text());
  EXPECT_EQ(p->format, "IES LM-63-2002");
  EXPECT_EQ(p->name, "test panel");
  EXPECT_DOUBLE_EQ(p->rated_lamp_flux_lm, 1000);
  EXPECT_DOUBLE_EQ(p->opening.width_m, 0.6);
  EXPECT_EQ(p->opening.shape, OpeningShape::kRectangle);
}

TEST(IesParserTest, TheOpeningsSignsGiveItsShape) {
  IesFile f;
  f.width = -0.25;
  f.length = 0;
  const auto disk = parse_ies(f.text());
  ASSERT_TRUE(disk.ok()) << disk.status();
  EXPECT_EQ(disk->opening.shape, OpeningShape::kDisk);
  EXPECT_DOUBLE_EQ(disk->opening.length_m, 0.25);
  f.height = 0.1;  // a vertical cylinder
  EXPECT_EQ(parse_ies(f.text())->opening.shape, OpeningShape::kUnsupported);
  f.width = f.length = f.height = 0;
  EXPECT_EQ(parse_ies(f.text())->opening.shape, OpeningShape::kNone);
}

TEST(IesParserTest, QuadrantSymmetryFoldsOntoTheFirstQuadrant) {
  IesFile f;
  f.horizontal = {0, 30, 90};
  f.candela = {{400, 300, 100, 0}, {380, 350, 200, 10}, {410, 250, 50, 5}};
  expect_matches_file(f);
  const auto p = parse_ies(f.text());
  // On the fold planes themselves.
  EXPECT_DOUBLE_EQ(p->distribution->at(180, 30), 300);  // C180 mirrors C0
  EXPECT_DOUBLE_EQ(p->distribution->at(270, 60), 50);
  EXPECT_DOUBLE_EQ(p->distribution->at(150, 30), 350);
}

TEST(IesParserTest, BilateralSymmetryAboutC0C180) {
  IesFile f;
  f.horizontal = {0, 45, 90, 135, 180};
  f.candela = {{1, 2, 3, 4}, {5, 6, 7, 8}, {9, 10, 11, 12}, {13, 14, 15, 16}, {17, 18, 19, 20}};
  expect_matches_file(f);
}

TEST(IesParserTest, BilateralSymmetryAboutC90C270) {
  IesFile f;
  f.horizontal = {90, 135, 180, 225, 270};
  f.candela = {{1, 2, 3, 4}, {5, 6, 7, 8}, {9, 10, 11, 12}, {13, 14, 15, 16}, {17, 18, 19, 20}};
  expect_matches_file(f);
  const auto p = parse_ies(f.text());
  EXPECT_DOUBLE_EQ(p->distribution->at(0, 30), 10);    // C0 mirrors C180
  EXPECT_DOUBLE_EQ(p->distribution->at(45, 30), 6);    // C45 mirrors C135
}

TEST(IesParserTest, NoSymmetryWrapsFromTheLastPlaneToC0) {
  IesFile f;
  f.horizontal = {0, 90, 180, 270};
  f.candela = {{1, 2, 3, 4}, {5, 6, 7, 8}, {9, 10, 11, 12}, {13, 14, 15, 16}};
  expect_matches_file(f);
  EXPECT_DOUBLE_EQ(parse_ies(f.text())->distribution->at(315, 0), 7);
}

TEST(IesParserTest, EveryVersionReadsTheSameTable) {
  for (const char* header : {"", "IESNA91", "IESNA:LM-63-1995", "IESNA:LM-63-2002",
                             "IES:LM-63-2019"}) {
    IesFile f;
    f.header = header;
    f.horizontal = {0, 90};
    f.candela = {{400, 300, 100, 0}, {380, 350, 200, 10}};
    expect_matches_file(f);
  }
  EXPECT_EQ(parse_ies(IesFile{.header = ""}.text())->format, "IES LM-63-1986");
  EXPECT_EQ(parse_ies(IesFile{.header = "IESNA91"}.text())->format, "IES LM-63-1991");
  EXPECT_EQ(parse_ies(IesFile{.header = "IES:LM-63-2019"}.text())->format, "IES LM-63-2019");
}

TEST(IesParserTest, MultiplierBallastAndTheBallastLampFactorOf1995) {
  IesFile f;
  f.multiplier = 2;
  f.ballast = 0.9;
  f.second = 0.5;
  expect_matches_file(f, 2 * 0.9);  // 2002: the second field is for future use
  f.header = "IESNA:LM-63-1995";
  expect_matches_file(f, 2 * 0.9 * 0.5);
  f.header = "IES:LM-63-2019";
  f.second = 1.10001;  // the file generation type
  expect_matches_file(f, 2 * 0.9);
}

TEST(IesParserTest, FeetAndAbsolutePhotometry) {
  IesFile f;
  f.units = 1;
  f.width = 2;
  f.lumens = -1;
  const auto p = parse_ies(f.text());
  ASSERT_TRUE(p.ok()) << p.status();
  EXPECT_DOUBLE_EQ(p->opening.width_m, 2 * 0.3048);
  EXPECT_EQ(p->rated_lamp_flux_lm, 0);
}

TEST(IesParserTest, TiltIncludeIsRead) {
  IesFile f;
  f.tilt = "TILT=INCLUDE\n1\n3\n0 45 90\n1.0 0.9 0.7";
  const auto p = parse_ies(f.text());
  ASSERT_TRUE(p.ok()) << p.status();
  EXPECT_EQ(p->tilt_geometry, 1);
  EXPECT_DOUBLE_EQ(tilt_factor(*p, 22.5), 0.95);
  EXPECT_DOUBLE_EQ(tilt_factor(*p, 120), 0.7);
  expect_matches_file(f);
}

TEST(IesParserTest, TypeBSymmetricInBothAngles) {
  IesFile f;
  f.type = 2;
  f.vertical = {0, 45, 90};
  f.horizontal = {0, 30, 90};
  f.candela = {{100, 50, 0}, {80, 40, 0}, {10, 5, 0}};
  const auto p = parse_ies(f.text());
  ASSERT_TRUE(p.ok()) << p.status();
  const auto& d = *p->distribution;
  EXPECT_EQ(d.type(), PhotometricType::kB);
  EXPECT_DOUBLE_EQ(d.at(-30, -45), 40);
  EXPECT_DOUBLE_EQ(d.at(15, 22.5), (100 + 50 + 80 + 40) / 4.0);
  EXPECT_DOUBLE_EQ(d.at(-15, -22.5), (100 + 50 + 80 + 40) / 4.0);
  EXPECT_EQ(d.at(120, 0), 0);
}

TEST(IesParserTest, CommasSeparateNumbersAndValuesMaySpanLines) {
  const std::string text =
      "IESNA:LM-63-2002\nTILT=NONE\n1,1000,1,3,1,1,2,0,0,0\n1 1 10\n0 45\n90\n0\n10\n20\n30\n";
  const auto p = parse_ies(text);
  ASSERT_TRUE(p.ok()) << p.status();
  EXPECT_DOUBLE_EQ(p->distribution->at(0, 67.5), 25);
}

struct Malformed {
  const char* name;
  std::string text;
  const char* error;
};

TEST(IesParserTest, MalformedFilesGetLineNumberedErrors) {
  IesFile short_list;
  short_list.vertical = {0, 30, 60};  // the header still says 4
  std::string short_text = short_list.text();
  short_text.replace(short_text.find("1 1000 1 3"), 10, "1 1000 1 4");
  IesFile base;
  const std::string good = base.text();
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  const std::vector<Malformed> corpus = {
      {"empty", "", "line 1: the file is empty"},
      {"no tilt", "IESNA:LM-63-2002\n[TEST] x\n", "line 2: no TILT= line"},
      {"tilt file", with("TILT=NONE", "TILT=lamp.tlt"), "line 4: TILT=lamp.tlt: a TILT file"},
      {"truncated", good.substr(0, good.size() - 6), "line 9: expected 4 candela values, found 2"},
      {"short vertical list", short_text, "line 7: expected 4 vertical angles, found 3"},
      {"nan", with("300", "nan"), "line 9: candela values 2: \"nan\" is not a finite number"},
      {"negative candela", with("300", "-300"), "line 9: candela values 2: -300 is negative"},
      {"type A", with("1 1 2 0.6", "1 3 2 0.6"), "line 5: photometric type: 3 (type A)"},
      {"absurd count", with("1 1000 1 4 1", "1 1000 1 4 99999999"),
       "line 5: number of horizontal angles: 1e+08 is not in [1, 3601]"},
      {"zero multiplier", with("1 1000 1 4", "1 1000 0 4"), "line 5: candela multiplier: 0"},
      {"descending", with("0 30 60 90", "0 60 30 90"),
       "line 7: vertical angles 3: 30 is not above the previous (60)"},
      {"bad symmetry", with("\n0\n400", "\n45\n400"), "line 8: horizontal angles: a single plane"},
      {"trailing", good + "7\n", "line 10: unexpected data after the 4 candela values"},
      {"units", with("1 1 2 0.6", "1 1 7 0.6"), "line 5: units type: 7 is not in [1, 2]"},
      {"word", with("1 1 40", "1 x 40"), "line 6: ballast-lamp photometric factor: \"x\""},
  };
  for (const Malformed& m : corpus) {
    const auto p = parse_ies(m.text);
    ASSERT_FALSE(p.ok()) << m.name;
    EXPECT_EQ(p.status().code(), absl::StatusCode::kInvalidArgument) << m.name;
    EXPECT_THAT(std::string(p.status().message()), HasSubstr(m.error)) << m.name;
  }
  EXPECT_FALSE(parse_ies(std::string(kMaxFileBytes + 1, ' ')).ok());
}

}  // namespace
}  // namespace luxbound::photometry
