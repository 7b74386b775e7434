#include <cmath>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_replace.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "luxbound/photometry/photometry.h"

namespace luxbound::photometry {
namespace {

using ::testing::HasSubstr;

// Intensity (cd/klm) of the synthetic distribution at a stored plane and gamma: distinct
// values per plane so that a wrong plane shows.
double stored_value(double c, double g) { return 100 + 2 * c + 0.5 * g; }

struct LdtFile {
  int isym = 0;
  int mc = 24;
  std::vector<double> gammas{0, 15, 30, 45, 60, 75, 90};
  double flux = 2000, conversion = 1;
  bool comma = false;

  std::vector<double> c_angles() const {
    std::vector<double> c;
    for (int i = 0; i < mc; ++i) c.push_back(360.0 * i / mc);
    return c;
  }
  std::vector<double> stored_planes() const {
    const auto c = c_angles();
    switch (isym) {
      case 1: return {0};
      case 2: return std::vector<double>(c.begin(), c.begin() + mc / 2 + 1);
      case 3: return std::vector<double>(c.begin() + mc / 4, c.begin() + 3 * mc / 4 + 1);
      case 4: return std::vector<double>(c.begin(), c.begin() + mc / 4 + 1);
      default: return c;
    }
  }
  std::string text() const {
    std::vector<std::string> l = {"luxbound test", "1", absl::StrCat(isym), absl::StrCat(mc),
                                  absl::StrCat(360.0 / mc), absl::StrCat(gammas.size()), "15",
                                  "report", "Test downlight", "TD-1", "td.ldt", "2026-12-22",
                                  "200", "0", "80", "150", "0", "10", "10", "10", "10", "95.5",
                                  "88.2", absl::StrCat(conversion), "0", "1", "1", "LED",
                                  absl::StrCat(flux), "3000", "80", "20"};
    for (int k = 0; k < 10; ++k) l.push_back("0.5");
    for (double c : c_angles()) l.push_back(absl::StrCat(c));
    for (double g : gammas) l.push_back(absl::StrCat(g));
    for (double c : stored_planes())
      for (double g : gammas) l.push_back(absl::StrCat(stored_value(c, g)));
    std::string s;
    for (std::string& line : l) {
      if (comma) line = absl::StrReplaceAll(line, {{".", ","}});
      s += line + "\r\n";
    }
    return s;
  }
};

// The symmetry's fold written here: the stored plane a C angle mirrors onto.
double fold(int isym, double c) {
  c = std::fmod(std::fmod(c, 360) + 360, 360);
  switch (isym) {
    case 1: return 0;
    case 2: return c > 180 ? 360 - c : c;
    case 3: return c < 90 ? 180 - c : (c > 270 ? 540 - c : c);
    case 4: {
      const double h = c > 180 ? 360 - c : c;
      return h > 90 ? 180 - h : h;
    }
    default: return c;
  }
}

TEST(LdtParserTest, EverySymmetryExpandsToItsFold) {
  for (int isym = 0; isym <= 4; ++isym) {
    for (bool comma : {false, true}) {
      LdtFile f;
      f.isym = isym;
      f.comma = comma;
      const auto p = parse_ldt(f.text());
      ASSERT_TRUE(p.ok()) << isym << ": " << p.status();
      // On the stored planes' nodes (C a multiple of 15), where no interpolation is involved,
      // and between them, where the reference interpolates the folded planes.
      for (double c = 0; c < 360; c += 15) {
        for (double g : f.gammas) {
          ASSERT_NEAR(p->distribution->at(c, g), stored_value(fold(isym, c), g) * 2, 1e-9)
              << "Isym " << isym << " C " << c << " gamma " << g;
        }
      }
      if (isym == 0 || isym == 1) {
        // stored_value is affine in C within a cell, so interpolation reproduces it, except in
        // the wrap cell (345 to 360).
        EXPECT_NEAR(p->distribution->at(7.5, 22.5), 2 * stored_value(isym ? 0 : 7.5, 22.5), 1e-9);
      }
      EXPECT_EQ(p->distribution->at(0, 91), 0);
      EXPECT_DOUBLE_EQ(p->rated_lamp_flux_lm, 2000);
      EXPECT_DOUBLE_EQ(p->opening.length_m, 0.15);
      EXPECT_TRUE(p->opening.circular);
      EXPECT_EQ(p->opening.shape, OpeningShape::kDisk);
      EXPECT_EQ(p->name, "Test downlight");
    }
  }
}

TEST(LdtParserTest, ConversionFactorScales) {
  LdtFile f;
  f.isym = 1;
  f.conversion = 1.5;
  const auto p = parse_ldt(f.text());
  ASSERT_TRUE(p.ok()) << p.status();
  EXPECT_NEAR(p->distribution->at(123, 30), stored_value(0, 30) * 2 * 1.5, 1e-9);
}

TEST(LdtParserTest, MalformedFilesGetLineNumberedErrors) {
  LdtFile f;
  f.isym = 1;
  const std::string good = f.text();
  auto replace_line = [&](int line, const std::string& to) {
    std::string s;
    int n = 1;
    size_t start = 0;
    while (start < good.size()) {
      const size_t end = good.find("\r\n", start);
      s += (n == line ? to : good.substr(start, end - start)) + "\r\n";
      start = end + 2;
      ++n;
    }
    return s;
  };
  struct Case {
    std::string text;
    const char* error;
  };
  const std::vector<Case> corpus = {
      {good.substr(0, 40), "the file ends before line"},
      {replace_line(3, "7"), "line 3: Isym: 7 is not in [0, 4]"},
      {replace_line(4, "-3"), "line 4: Mc (number of C-planes): -3 is not in"},
      {replace_line(6, "x"), "line 6: Ng (intensities per C-plane): \"x\" is not a finite number"},
      {replace_line(29, "0"), "line 29: total luminous flux of lamps (set 1): 0 must be > 0"},
      {replace_line(24, "nan"), "line 24: conversion factor: \"nan\" is not a finite number"},
      {replace_line(75, "-5"), "line 75: luminous intensities 2: -5 is negative"},
      {good.substr(0, good.size() - 8), "expected 7 luminous intensities, found 6"},
      {good + "1\r\n", "unexpected data after the 7 luminous intensities"},
      {replace_line(67, "9999"), "line 67: gamma angles 1: 9999 is outside [0, 180]"},
  };
  for (const Case& c : corpus) {
    const auto p = parse_ldt(c.text);
    ASSERT_FALSE(p.ok()) << c.error;
    EXPECT_THAT(std::string(p.status().message()), HasSubstr(c.error));
  }
  LdtFile odd;
  odd.isym = 4;
  odd.mc = 6;
  EXPECT_THAT(std::string(parse_ldt(odd.text()).status().message()),
              HasSubstr("line 4: Mc: 6 must be a multiple of 4 for Isym 4"));
}

}  // namespace
}  // namespace luxbound::photometry
