// SourceSizeField: its cell locator must give exactly the scan over all
// controls (the definition), wherever the controls are and however many.
#include "core/sizing/source_size_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/sizing/combined_size.h"

namespace bicameral {
namespace {

EdgeSizeLaw law(double local, double radius, double global, TransitionScheme scheme = TransitionScheme::kStaged) {
  EdgeSizeLawParams p;
  p.local_size = local;
  p.radius = radius;
  p.global_size = global;
  p.scheme = scheme;
  return *EdgeSizeLaw::create(p);
}

// The definition: every control tested at every point.
double scan(const std::vector<EdgeSizeLaw>& laws, const std::vector<Vec3>& sources, double sg, const Vec3& p) {
  SizeCombiner c(sg);
  for (std::size_t k = 0; k < laws.size(); ++k) {
    const double d = (p - sources[k]).norm();
    if (d < laws[k].reaches_global_at()) c.add(laws[k].size_at(d));
  }
  return c.result();
}

void expect_same_as_scan(const std::vector<EdgeSizeLaw>& laws, const std::vector<Vec3>& sources, double sg,
                         double spread, int queries, std::uint64_t seed) {
  const SourceSizeField field(laws, sources, sg);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.2 * spread, 1.2 * spread);
  for (int i = 0; i < queries; ++i) {
    const Vec3 p(u(rng), u(rng), i % 3 == 0 ? u(rng) : 0.0);
    ASSERT_EQ(field.size_at(p), scan(laws, sources, sg, p)) << p.transpose();
  }
  // At and around each source, and just inside / outside each reach.
  for (std::size_t k = 0; k < laws.size(); ++k) {
    const double r = laws[k].reaches_global_at();
    for (double d : {0.0, 0.5 * r, r * (1 - 1e-15), r, r * (1 + 1e-15)})
      for (const Vec3& dir : {Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(1, 1, 1).normalized()}) {
        const Vec3 p = sources[k] + d * dir;
        ASSERT_EQ(field.size_at(p), scan(laws, sources, sg, p)) << "control " << k << " d " << d;
      }
  }
}

TEST(SourceSizeField, NoControlsIsGlobalEverywhere) {
  const SourceSizeField field({}, {}, 4.0);
  EXPECT_EQ(field.size_at(Vec3(1, 2, 3)), 4.0);
  EXPECT_EQ(field.size_at(Vec3(NAN, 0, 0)), 4.0);
}

TEST(SourceSizeField, GridOfInteriorPointsMatchesTheScan) {
  std::vector<EdgeSizeLaw> laws;
  std::vector<Vec3> sources;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 4; ++j) {
      laws.push_back(law(0.25, 6, 4));
      sources.emplace_back(100 + 200 * i, 125 + 250 * j, 0);
    }
  expect_same_as_scan(laws, sources, 4.0, 1000, 200000, 1);
}

TEST(SourceSizeField, OverlappingMixedAndReverseControlsMatchTheScan) {
  std::vector<EdgeSizeLaw> laws;
  std::vector<Vec3> sources;
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(0, 100), s(0.2, 12), r(0.5, 25);
  for (int k = 0; k < 300; ++k) {
    laws.push_back(law(s(rng), r(rng), 8, k % 4 == 0 ? TransitionScheme::kImmediate : TransitionScheme::kStaged));
    sources.emplace_back(u(rng), u(rng), k % 2 ? u(rng) : 0.0);
  }
  expect_same_as_scan(laws, sources, 8.0, 100, 100000, 3);
}

TEST(SourceSizeField, FarApartControlsStayCheapAndExact) {
  // Two tiny zones a million units apart: the cell budget, not the spread,
  // sets the grid, and the answer is still the scan's.
  std::vector<EdgeSizeLaw> laws = {law(0.01, 0.05, 1), law(0.02, 0.05, 1)};
  std::vector<Vec3> sources = {Vec3(0, 0, 0), Vec3(1e6, -1e6, 3e5)};
  expect_same_as_scan(laws, sources, 1.0, 1e6, 20000, 4);
  const SourceSizeField field(laws, sources, 1.0);
  EXPECT_EQ(field.size_at(Vec3(0, 0, 0)), 0.01);
  EXPECT_EQ(field.size_at(Vec3(1e6, -1e6, 3e5)), 0.02);
  EXPECT_EQ(field.size_at(Vec3(5e5, 0, 0)), 1.0);
}

}  // namespace
}  // namespace bicameral
