// flatten_face and its attempts on the curved test surfaces: one-to-one
// (0 flipped triangles, no boundary crossing) with every method, the
// expected method chosen, faces with holes, and the faces that cannot be
// flattened rejected with FailedPrecondition naming the face.
#include "core/flatten/flatten_face.h"

#include <gtest/gtest.h>

#include "core/flatten/boundary_first_map.h"
#include "core/flatten/check_embedding.h"
#include "core/flatten/least_squares_conformal_map.h"
#include "core/geom/predicates.h"
#include "core/io/read_surface.h"
#include "tests/core/flatten/test_surfaces.h"

namespace bicameral {
namespace {

TopoFace faces_with_id(const Surface& s, int id) {
  TopoFace f;
  f.id = id;
  for (int t = 0; t < static_cast<int>(s.triangles.size()); ++t)
    if (s.face_ids.empty() || s.face_ids[t] == id) f.triangles.push_back(t);
  return f;
}

// A spherical cap with two holes punched on either side of its pole.
Surface two_holed_cap() {
  const double r = 10, phi = 0.45;
  const Surface cap = test::sphere_zone(r, M_PI / 3, 0.6);
  return test::punch(test::punch(cap, r * Vec3(std::sin(phi), 0, std::cos(phi)), 1.5),
                     r * Vec3(-std::sin(phi), 0, std::cos(phi)), 2.5);
}

struct Case {
  const char* name;
  Surface surface;
  std::size_t holes;
};

std::vector<Case> curved_cases() {
  auto plate = read_surface_file(std::string(BICAMERAL_TEST_DATA) + "/curved_plate.msh");
  EXPECT_TRUE(plate.ok()) << plate.status();
  std::vector<Case> cases;
  cases.push_back({"curved_plate", plate.ok() ? *plate : Surface{}, 0});
  cases.push_back({"spherical_cap", test::sphere_zone(10, M_PI / 3, 0.6), 0});
  cases.push_back({"hemisphere", test::sphere_zone(10, M_PI / 2, 0.6), 0});
  cases.push_back({"full_cylinder", test::cylinder(5, 6, 0.4), 1});
  cases.push_back({"spherical_zone", test::sphere_zone(10, 2.0, 0.6, 0.5), 1});
  cases.push_back({"bumpy_grid", test::bumpy_grid(30, 0.6, 6), 0});
  cases.push_back({"cap_with_two_holes", two_holed_cap(), 2});
  return cases;
}

void expect_one_to_one(const Flattening& f, const char* what) {
  const EmbeddingCheck check = check_embedding(f.uv, f.disc);
  EXPECT_EQ(check.flipped, 0u) << what;
  EXPECT_EQ(check.boundary_crossings, 0u) << what;
  EXPECT_EQ(f.uv.size(), f.disc.points.size()) << what;
}

TEST(FlattenFace, EveryMethodIsOneToOneOnEveryCurvedCase) {
  for (const Case& c : curved_cases()) {
    SCOPED_TRACE(c.name);
    const TopoFace face = faces_with_id(c.surface, 1);
    auto first = flatten_face(c.surface, face);
    ASSERT_TRUE(first.ok()) << first.status();
    EXPECT_EQ(first->disc.holes.size(), c.holes);
    expect_one_to_one(*first, "default");
    EXPECT_EQ(first->method, FlattenMethod::kBoundaryFirst);
    EXPECT_EQ(first->rejected_flips + first->rejected_crossings, 0u);

    FlattenOptions fixed;
    fixed.try_free_boundary = false;
    for (const double lambda : {1.0, 0.5, 0.0}) {
      fixed.fixed.conformal_weight = lambda;
      auto map = flatten_face(c.surface, face, fixed);
      ASSERT_TRUE(map.ok()) << map.status();
      EXPECT_EQ(map->method, FlattenMethod::kFixedBlend) << lambda;
      expect_one_to_one(*map, "fixed blend");
    }
    fixed.fixed.uniform = true;
    auto tutte = flatten_face(c.surface, face, fixed);
    ASSERT_TRUE(tutte.ok()) << tutte.status();
    expect_one_to_one(*tutte, "uniform");

    auto lscm = least_squares_conformal_map(first->disc);
    ASSERT_TRUE(lscm.ok()) << lscm.status();
    EXPECT_EQ(check_embedding(*lscm, first->disc).flipped, 0u) << "lscm";
  }
}

// The holes come out clockwise, inside the counter-clockwise outer loop.
TEST(FlattenFace, HolesAreClockwiseInsideTheOuterLoop) {
  const Surface s = two_holed_cap();
  auto f = flatten_face(s, faces_with_id(s, 1));
  ASSERT_TRUE(f.ok()) << f.status();
  ASSERT_EQ(f->disc.holes.size(), 2u);
  auto area = [&](const std::vector<int>& loop) {
    double a = 0;
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Vec2 &p = f->uv[loop[i]], &q = f->uv[loop[(i + 1) % loop.size()]];
      a += 0.5 * (p.x() * q.y() - q.x() * p.y());
    }
    return a;
  };
  const double outer = area(f->disc.outer_loop);
  EXPECT_GT(outer, 0);
  for (const auto& hole : f->disc.holes) {
    EXPECT_LT(area(hole), 0);
    EXPECT_LT(-area(hole), 0.1 * outer);
  }
}

TEST(FlattenFace, ObtuseTrianglesFallBackToMeanValueWeightsRowByRow) {
  const Surface s = test::bumpy_grid(30, 0.6, 6);
  FlattenOptions fixed;
  fixed.try_free_boundary = false;
  auto map = flatten_face(s, faces_with_id(s, 1), fixed);
  ASSERT_TRUE(map.ok()) << map.status();
  EXPECT_GT(map->mean_value_rows, 0u);  // negative cotangents were met ...
  EXPECT_LT(map->mean_value_rows, map->disc.real_nodes);  // ... in some rows only
  expect_one_to_one(*map, "fixed with fallback rows");
}

TEST(FlattenFace, FixedBoundaryPutsTheOuterLoopOnACircle) {
  const Surface s = test::sphere_zone(10, M_PI / 3, 0.6);
  FlattenOptions fixed;
  fixed.try_free_boundary = false;
  auto map = flatten_face(s, faces_with_id(s, 1), fixed);
  ASSERT_TRUE(map.ok());
  const double r0 = map->uv[map->disc.outer_loop[0]].norm();
  for (int v : map->disc.outer_loop) EXPECT_NEAR(map->uv[v].norm(), r0, 1e-9 * r0);
}

TEST(FlattenFace, ChartAreaEqualsSurfaceArea) {
  const Surface s = test::sphere_zone(10, M_PI / 3, 0.6);
  auto f = flatten_face(s, faces_with_id(s, 1));
  ASSERT_TRUE(f.ok());
  double a2 = 0, a3 = 0;
  for (std::size_t t = 0; t < f->disc.real_triangles; ++t) {
    const auto& tri = f->disc.triangles[t];
    a2 += 0.5 * signed_area2(f->uv[tri[0]], f->uv[tri[1]], f->uv[tri[2]]);
    a3 += 0.5 * (f->disc.points[tri[1]] - f->disc.points[tri[0]]).cross(f->disc.points[tri[2]] - f->disc.points[tri[0]]).norm();
  }
  EXPECT_NEAR(a2, a3, 1e-9 * a3);
}

// A developable face unrolls isometrically: every edge keeps its length.
TEST(FlattenFace, BoundaryFirstUnrollsAHalfCylinderIsometrically) {
  const Surface s = test::cylinder(5, 6, 0.4, 2);
  auto disc = make_face_disc(s, faces_with_id(s, 1));
  ASSERT_TRUE(disc.ok()) << disc.status();
  auto uv = boundary_first_map(*disc);
  ASSERT_TRUE(uv.ok()) << uv.status();
  double worst = 0;
  for (const auto& t : disc->triangles)
    for (int k = 0; k < 3; ++k) {
      const double l3 = (disc->points[t[(k + 1) % 3]] - disc->points[t[k]]).norm();
      const double l2 = ((*uv)[t[(k + 1) % 3]] - (*uv)[t[k]]).norm();
      worst = std::max(worst, std::abs(l2 / l3 - 1));
    }
  EXPECT_LT(worst, 1e-9);  // the aligned grid is exactly developable
}

TEST(FlattenFace, ClosedSphereIsFailedPreconditionNamingTheFace) {
  const Surface s = test::sphere_zone(10, M_PI, 2.0);
  TopoFace face = faces_with_id(s, 1);
  face.id = 7;
  auto f = flatten_face(s, face);
  EXPECT_EQ(f.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(f.status().message().find("face 7"), std::string::npos) << f.status();
  EXPECT_NE(f.status().message().find("closed"), std::string::npos) << f.status();
}

TEST(FlattenFace, TorusIsFailedPreconditionNamingTheGenus) {
  const Surface s = test::torus(10, 3, 40, 12);
  auto f = flatten_face(s, faces_with_id(s, 1));
  EXPECT_EQ(f.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(f.status().message().find("face 1"), std::string::npos) << f.status();
}

TEST(FlattenFace, TorusWithAHoleHasGenusOne) {
  Surface s = test::torus(10, 3, 40, 12);
  s.triangles.erase(s.triangles.begin(), s.triangles.begin() + 2);  // open one quad
  s.face_ids.resize(s.triangles.size());
  auto f = flatten_face(s, faces_with_id(s, 1));
  EXPECT_EQ(f.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(f.status().message().find("genus 1"), std::string::npos) << f.status();
}

TEST(FlattenFace, TwoPiecesInOneFaceAreFailedPrecondition) {
  Surface s = test::sphere_zone(10, M_PI / 4, 2.0);
  const Surface other = test::sphere_zone(5, M_PI / 4, 2.0);
  const int offset = static_cast<int>(s.nodes.size());
  for (const Vec3& p : other.nodes) s.nodes.push_back(p + Vec3(40, 0, 0));
  for (auto t : other.triangles) s.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  s.face_ids.assign(s.triangles.size(), 1);
  auto f = flatten_face(s, faces_with_id(s, 1));
  EXPECT_EQ(f.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(f.status().message().find("2 separate pieces"), std::string::npos) << f.status();
}

}  // namespace
}  // namespace bicameral
