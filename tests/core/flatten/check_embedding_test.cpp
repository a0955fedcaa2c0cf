// check_embedding: a good flattening passes; a node pushed across its
// neighbours flips triangles; a boundary pulled across the chart crosses.
#include "core/flatten/check_embedding.h"

#include <gtest/gtest.h>

#include "core/flatten/flatten_face.h"
#include "tests/core/flatten/test_surfaces.h"

namespace bicameral {
namespace {

Flattening cap() {
  const Surface s = test::sphere_zone(10, M_PI / 3, 1.0);
  TopoFace face;
  face.id = 1;
  for (int t = 0; t < static_cast<int>(s.triangles.size()); ++t) face.triangles.push_back(t);
  auto f = flatten_face(s, face);
  EXPECT_TRUE(f.ok()) << f.status();
  return *f;
}

TEST(CheckEmbedding, AGoodFlatteningPasses) {
  const Flattening f = cap();
  EXPECT_TRUE(check_embedding(f.uv, f.disc).ok());
}

TEST(CheckEmbedding, AFoldedInteriorNodeFlipsItsTriangles) {
  Flattening f = cap();
  f.uv[0] += Vec2(5, 0);  // the pole, far past its ring
  const EmbeddingCheck check = check_embedding(f.uv, f.disc);
  EXPECT_GT(check.flipped, 0u);
  EXPECT_EQ(check.boundary_crossings, 0u);
}

TEST(CheckEmbedding, ABoundaryPulledAcrossTheChartCrosses) {
  Flattening f = cap();
  const int v = f.disc.outer_loop[0];
  f.uv[v] = -1.5 * f.uv[v];  // past the opposite side of the rim
  const EmbeddingCheck check = check_embedding(f.uv, f.disc);
  EXPECT_GT(check.boundary_crossings, 0u);
  EXPECT_FALSE(check.ok());
}

TEST(CheckEmbedding, TouchingLoopsCount) {
  // Two holes' worth of loops: a cylinder's hole loop moved onto its outer loop.
  const Surface s = test::cylinder(5, 4, 0.8);
  TopoFace face;
  face.id = 1;
  for (int t = 0; t < static_cast<int>(s.triangles.size()); ++t) face.triangles.push_back(t);
  auto f = flatten_face(s, face);
  ASSERT_TRUE(f.ok());
  ASSERT_EQ(f->disc.holes.size(), 1u);
  EXPECT_TRUE(check_embedding(f->uv, f->disc).ok());
  f->uv[f->disc.holes[0][0]] = 0.5 * (f->uv[f->disc.outer_loop[0]] + f->uv[f->disc.outer_loop[1]]);
  EXPECT_GT(check_embedding(f->uv, f->disc).boundary_crossings, 0u);
}

}  // namespace
}  // namespace bicameral
