// The reference scene of ../shared/scenes/cornell: luxbound's ranges against values computed
// independently (exact direct light; Radiance for the interreflections).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "luxbound/solve.h"
#include "server/api/scene_conversion.h"
#include "server/api/scene_json.h"
#include "support/scheme_names.h"

namespace luxbound {
namespace {

struct Reference {
  double direct, total, total_uncertainty;
};

std::map<std::string, Reference> read_reference(const std::string& path) {
  std::ifstream in(path);
  std::map<std::string, Reference> out;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string id, a, b, c;
    std::getline(ss, id, ',');
    std::getline(ss, a, ',');
    std::getline(ss, b, ',');
    std::getline(ss, c, ',');
    out[id] = {std::stod(a), std::stod(b), std::stod(c)};
  }
  return out;
}

// Both schemes of interreflection bounds (MATH.md 4 and 6).
class CornellReference : public ::testing::TestWithParam<Scheme> {
 protected:
  void SetUp() override {
    const std::string dir = std::string(LUXBOUND_SHARED_DIR) + "/scenes/cornell/";
    auto proto = api::scene_from_file(dir + "scene.json");
    ASSERT_TRUE(proto.ok()) << proto.status();
    auto scene = api::to_engine_scene(*proto);
    ASSERT_TRUE(scene.ok()) << scene.status();
    scene_ = *scene;
    reference_ = read_reference(dir + "reference.csv");
    ASSERT_EQ(reference_.size(), scene_.points.size());
  }

  SolveResult solve_with_budget(const Scene& scene, Criterion c = Criterion::kExhaustive) {
    Targets t;
    t.scheme = GetParam();
    t.criterion = c;
    t.max_relative_width = 0.02;
    t.budget.max_elements = 4000;
    auto r = solve(scene, t);
    EXPECT_TRUE(r.ok()) << r.status();
    return r.ok() ? *r : SolveResult{};
  }

  Scene scene_;
  std::map<std::string, Reference> reference_;
};

TEST_P(CornellReference, DirectRangesContainTheExactDirectLight) {
  Scene direct = scene_;
  for (Surface& s : direct.surfaces) s.reflectance = 0;
  const SolveResult r = solve_with_budget(direct);
  ASSERT_EQ(r.points.size(), reference_.size());
  for (const PointResult& p : r.points) {
    const double exact = reference_.at(p.id).direct;
    const double slack = 2e-4 * exact + 1e-9;  // the reference's own stated accuracy
    EXPECT_LE(p.illuminance_lux.lower, exact + slack) << p.id;
    EXPECT_GE(p.illuminance_lux.upper, exact - slack) << p.id;
  }
}

// Every criterion whose ranges are guaranteed.
TEST_P(CornellReference, TotalRangesContainTheReferenceWithInterreflections) {
  for (Criterion c : {Criterion::kSimple, Criterion::kExhaustive, Criterion::kExhaustiveLinear,
                      Criterion::kCertified}) {
    const SolveResult r = solve_with_budget(scene_, c);
    ASSERT_EQ(r.points.size(), reference_.size());
    for (const PointResult& p : r.points) {
      const Reference& ref = reference_.at(p.id);
      EXPECT_LE(p.illuminance_lux.lower, ref.total + ref.total_uncertainty)
          << p.id << " criterion " << static_cast<int>(c);
      EXPECT_GE(p.illuminance_lux.upper, ref.total - ref.total_uncertainty)
          << p.id << " criterion " << static_cast<int>(c);
    }
  }
}

// The residual scheme's estimate (a linear field per element, MATH.md 6b) converges to the
// reference as the elements shrink: its mean error over the points falls with the budget.
class CornellEstimate : public CornellReference {};

TEST_P(CornellEstimate, ConvergesToTheReference) {
  double previous = 1e300;
  for (int64_t elements : {250, 1000, 4000}) {
    Targets t;
    t.scheme = GetParam();
    t.max_relative_width = 1e-4;  // out of reach: the budget decides the mesh
    t.budget.max_elements = elements;
    auto r = solve(scene_, t);
    ASSERT_TRUE(r.ok()) << r.status();
    double error = 0;
    for (const PointResult& p : r->points) {
      const Reference& ref = reference_.at(p.id);
      error += std::fabs(p.illuminance_lux.estimate - ref.total) / ref.total;
    }
    error /= static_cast<double>(r->points.size());
    std::printf("%lld elements: mean relative error of the estimate %.4f\n",
                static_cast<long long>(r->stats.elements), error);
    EXPECT_LT(error, previous) << elements << " elements";
    previous = error;
  }
  // Measured 16.1%, 10.1% and 6.3% (the constant scheme's estimate: 13.7%, 9.4%, 4.9%): it
  // converges, at first order so far (the estimate leaves out the sources' moments g.M1).
  EXPECT_LT(previous, 0.08);
}

INSTANTIATE_TEST_SUITE_P(Schemes, CornellReference,
                         ::testing::Values(Scheme::kConstant, Scheme::kResidual),
                         testing::scheme_name);
INSTANTIATE_TEST_SUITE_P(Residual, CornellEstimate, ::testing::Values(Scheme::kResidual),
                         testing::scheme_name);

}  // namespace
}  // namespace luxbound
