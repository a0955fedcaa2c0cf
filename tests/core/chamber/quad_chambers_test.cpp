// File: quad_chambers_test.cpp
// Quad chambers through the real pipeline (issue 4's quad targets): in a
// quad face every chamber is a right-triangle lattice at 2 s_l whose square
// cells pair and split into 4 squares. Over the chamber quads of face 0:
// scaled Jacobian >= 0.9 for at least 95%, none below 0.5, sides within
// [0.8, 1.25] s_l for 95%; the whole face all quads, valid and at scaled
// Jacobian >= 0.75. Each case prints what it measured.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <map>

#include "tests/core/chamber/chamber_test_support.h"

namespace bicameral {
namespace {

using testing::control;
constexpr double kSqrt3 = 1.7320508075688772;

struct QuadChamberStats {
  std::size_t quads = 0;
  double min_sj = 1, share_09 = 0, share_length = 0;
  // Issue 21's near-ideal: scaled Jacobian >= 0.9 and mid-line aspect <= 1.5.
  double share_ideal = 0, worst_aspect = 1;
};

// The ratio of the quad's mid-lines (quad_aspect2, in 3D).
double mid_line_aspect(const FaceMesh& f, std::size_t e) {
  const auto p = [&](int k) { return f.nodes[f.elements[4 * e + k]]; };
  const double a = (p(1) + p(2) - p(0) - p(3)).norm(), b = (p(2) + p(3) - p(0) - p(1)).norm();
  return std::max(a, b) / std::min(a, b);
}

QuadChamberStats quad_chamber_stats(const FaceMesh& f, double target) {
  QuadChamberStats s;
  std::size_t good = 0, ideal = 0, edges = 0, sized = 0;
  for (std::size_t e = 0; e < f.element_count(); ++e) {
    if (f.zones[e] != Zone::kChamber) continue;
    const Vec3 n = (f.nodes[f.elements[4 * e + 2]] - f.nodes[f.elements[4 * e]])
                       .cross(f.nodes[f.elements[4 * e + 3]] - f.nodes[f.elements[4 * e + 1]])
                       .normalized();
    double sj = 1;
    for (int k = 0; k < 4; ++k) {
      const Vec3& p = f.nodes[f.elements[4 * e + k]];
      const Vec3 a = f.nodes[f.elements[4 * e + (k + 1) % 4]] - p, b = f.nodes[f.elements[4 * e + (k + 3) % 4]] - p;
      sj = std::min(sj, a.cross(b).dot(n) / (a.norm() * b.norm()));
      const double l = a.norm() / target;
      ++edges;
      sized += l >= 0.8 && l <= 1.25;
    }
    ++s.quads;
    const double aspect = mid_line_aspect(f, e);
    good += sj >= 0.9;
    ideal += sj >= 0.9 && aspect <= 1.5;
    s.min_sj = std::min(s.min_sj, sj);
    s.worst_aspect = std::max(s.worst_aspect, aspect);
  }
  if (s.quads > 0) s.share_09 = static_cast<double>(good) / s.quads;
  if (s.quads > 0) s.share_ideal = static_cast<double>(ideal) / s.quads;
  if (edges > 0) s.share_length = static_cast<double>(sized) / edges;
  return s;
}

// The quad targets, unless a case states what it reaches instead.
// A graded quad chamber alone on the plate at s_g 8: the face is all
// quads, none inverted, scaled Jacobian >= 0.75 everywhere; the chamber's
// figures.
QuadChamberStats plate_quad_chamber(const LocalControl& c) {
  auto m = testing::run(testing::sample("plate.msh"), 8.0, {c}, ElementType::kQuad);
  EXPECT_EQ(m.faces.size(), 1u);
  if (m.faces.size() != 1) return {};
  EXPECT_EQ(m.faces[0].quality.triangles, 0u);
  EXPECT_EQ(m.faces[0].quality.inverted, 0u);
  EXPECT_GE(m.faces[0].quality.quad.scaled_jacobian.min, 0.75);
  return quad_chamber_stats(m.faces[0].mesh, 1.0);
}

struct Targets {
  double share_09 = 0.95, min_sj = 0.5, share_length = 0.95;
};

void check(const char* name, const Surface& surface, std::vector<LocalControl> controls, Targets t = {}) {
  const double target = controls[0].local_size;
  auto m = testing::run(surface, 8.0, std::move(controls), ElementType::kQuad);
  ASSERT_FALSE(m.faces.empty());
  for (const auto& f : m.faces) {
    EXPECT_EQ(f.mesh.element_type, ElementType::kQuad);
    EXPECT_EQ(f.quality.triangles, 0u);
    EXPECT_EQ(f.quality.inverted, 0u);
    EXPECT_GE(f.quality.quad.scaled_jacobian.min, 0.75);  // issue 5's all-quad target, over the whole face
  }
  const QuadChamberStats s = quad_chamber_stats(m.faces[0].mesh, target);
  std::printf("[quad chamber] %-10s %zu quads, SJ min %.3f, >= 0.9: %.3f, sides in [0.8, 1.25] s_l: %.3f; "
              "face SJ min %.3f\n",
              name, s.quads, s.min_sj, s.share_09, s.share_length, m.faces[0].quality.quad.scaled_jacobian.min);
  EXPECT_GT(s.quads, 20u);
  EXPECT_GE(s.share_09, t.share_09);
  EXPECT_GE(s.min_sj, t.min_sj);
  EXPECT_GE(s.share_length, t.share_length);
}

std::vector<Vec2> regular_polygon(int n, double radius) {
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i) p.push_back(radius * Vec2(std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n)));
  return p;
}

TEST(QuadChambers, InteriorPoint) {
  check("interior", testing::sample("plate.msh"), {control(SourceKind::kFacePoint, {50, 50, 0}, 0.5, 5)});
}
TEST(QuadChambers, EdgeInteriorPoint) {
  check("edge", testing::sample("plate.msh"), {control(SourceKind::kEdgePoint, {50, 0, 0}, 0.5, 5)});
}
TEST(QuadChambers, Corner60) {
  // The quadrant's grid mapped in polar coordinates (quad_corner.h) on sides
  // spaced 1.25 s_l: only the corner quad keeps the 60° angle (SJ 0.866).
  // The affine grid made every quad the 60/120 rhombus.
  check("corner60", testing::polygon_plate({{0, 0}, {40, 0}, {20, 20 * kSqrt3}}),
        {control(SourceKind::kFaceVertex, {0, 0, 0}, 0.5, 5)});
}
TEST(QuadChambers, Corner120) {
  // Polar as well, on sides spaced 0.866 s_l (one or two sectors of affine
  // rhombi would have SJ 0.866).
  check("corner120", testing::polygon_plate(regular_polygon(6, 30)),
        {control(SourceKind::kFaceVertex, {30, 0, 0}, 0.5, 5)});
}
TEST(QuadChambers, Corner90) {
  check("corner90", testing::sample("plate.msh"), {control(SourceKind::kFaceVertex, {100, 0, 0}, 0.5, 5)});
}
TEST(QuadChambers, Corner135) {
  // Two sectors of 67.5° rhombi (scaled Jacobian 0.924): with one sector of
  // 135° (α/90° = 1.5 rounded down) the cells had SJ 0.707, the pairing
  // made 67.5° rhombi across them and left a kite triple along every side.
  check("corner135", testing::polygon_plate(regular_polygon(8, 30)),
        {control(SourceKind::kFaceVertex, {30, 0, 0}, 0.5, 5)});
}
// Issue 5's quad targets where a residual quad met a 135° corner it could
// not open: at an octagon's corners, and at the tip of the corner chamber's
// rim (a 135° notch in the residual). Each had one quad with that whole
// angle, scaled Jacobian 0.707; the 7-split gives the corner two quads.
TEST(QuadChambers, ObtuseCornersOutsideTheChamberMeetTheResidualTargets) {
  for (bool with_chamber : {false, true}) {
    std::vector<LocalControl> controls;
    if (with_chamber) controls.push_back(control(SourceKind::kFaceVertex, {30, 0, 0}, 0.5, 5));
    auto m = testing::run(testing::polygon_plate(regular_polygon(8, 30)), 8.0, controls, ElementType::kQuad);
    ASSERT_EQ(m.faces.size(), 1u);
    const QualityStats& q = m.faces[0].quality;
    std::printf("[quad octagon] chamber %d: %llu quads, SJ min %.3f, angles %.1f-%.1f\n", with_chamber,
                static_cast<unsigned long long>(q.quads), q.quad.scaled_jacobian.min, q.quad.min_angle_deg.min,
                q.quad.max_angle_deg.max);
    EXPECT_EQ(q.triangles, 0u);
    EXPECT_EQ(q.inverted, 0u);
    EXPECT_GE(q.quad.scaled_jacobian.min, 0.75);
    EXPECT_GE(q.quad.min_angle_deg.min, 50.0);
    EXPECT_LE(q.quad.max_angle_deg.max, 130.0);
  }
}
TEST(QuadChambers, Corner270) {
  check("corner270", testing::polygon_plate({{0, 0}, {60, 0}, {60, 30}, {30, 30}, {30, 60}, {0, 60}}),
        {control(SourceKind::kFaceVertex, {30, 30, 0}, 0.5, 5)});
}
TEST(QuadChambers, Colliding) {
  check("colliding", testing::sample("plate.msh"),
        {control(SourceKind::kFacePoint, {40, 50, 0}, 0.5, 5), control(SourceKind::kFacePoint, {52, 50, 0}, 0.5, 5)});
}
// What prepare_surface says of one control on the plate at s_g 8.
absl::Status prepare_plate(const LocalControl& c, ElementType element) {
  SizingRequest sizing;
  sizing.global_size = 8;
  sizing.element_type = element;
  sizing.local_controls = {c};
  return prepare_surface(testing::sample("plate.msh"), sizing, {}, PipelineLimits{}).status();
}

TEST(QuadChambers, EvenLayerCount) {
  LocalControl c = control(SourceKind::kFacePoint, {50, 50, 0}, 0.5, 5);
  c.layer_count = 10;  // 10 rings of quads, R / 10 = s_l thick
  check("count 10", testing::sample("plate.msh"), {c});
  // About an edge source an odd ring count would leave half cells against the boundary.
  LocalControl e = control(SourceKind::kEdgePoint, {50, 0, 0}, 0.5, 5);
  e.layer_count = 7;
  const absl::Status st = prepare_plate(e, ElementType::kQuad);
  EXPECT_EQ(st.code(), absl::StatusCode::kUnimplemented);
  EXPECT_NE(st.message().find("sizing.local_controls[0].layers.count"), std::string::npos) << st;
}

// The square zone (the default for quads) is the square box of the paper:
// (2N)² quads for N rings, the 2 x 2 seed along `dir`; an odd N centres the
// cells on the source (the split of the central cell is the seed).
TEST(QuadChambers, SquareBoxOfAnyRingCountAlongItsDirection) {
  for (int n : {5, 7, 10}) {
    for (const Vec3& dir : {Vec3(0, 0, 0), Vec3(1, 1, 0)}) {
      LocalControl c = control(SourceKind::kFacePoint, {50, 50, 0}, 0.5, 5);
      c.layer_count = n;
      c.direction = dir;
      auto m = testing::run(testing::sample("plate.msh"), 8.0, {c}, ElementType::kQuad);
      ASSERT_EQ(m.faces.size(), 1u);
      const FaceMesh& f = m.faces[0].mesh;
      const QuadChamberStats s = quad_chamber_stats(f, 5.0 / n);
      EXPECT_EQ(s.quads, static_cast<std::size_t>(4 * n * n)) << n;
      EXPECT_GE(s.min_sj, 0.999) << n;
      EXPECT_GE(s.share_length, 0.999) << n;
      EXPECT_GE(m.faces[0].quality.quad.scaled_jacobian.min, 0.75) << n;
      // Every chamber node inside the square of half-side R along dir, some on it;
      // a node at the source (the seed's centre).
      const Vec3 u = dir.isZero() ? Vec3(1, 0, 0) : dir.normalized(), v(-u.y(), u.x(), 0);
      double far = 0, nearest = INFINITY;
      for (std::size_t e = 0; e < f.element_count(); ++e) {
        if (f.zones[e] != Zone::kChamber) continue;
        for (int k = 0; k < 4; ++k) {
          const Vec3 d = f.nodes[f.elements[4 * e + k]] - Vec3(50, 50, 0);
          far = std::max({far, std::abs(d.dot(u)), std::abs(d.dot(v))});
          nearest = std::min(nearest, d.norm());
        }
      }
      EXPECT_NEAR(far, 5.0, 1e-9) << n;
      EXPECT_LT(nearest, 1e-9) << n;
    }
  }
}

// The paper's eq. 8 case of ../shared/data/README.md: six Fibonacci layers
// to R = 10 (radii 0.5, 1, 2, 3.5, 6, 10) as polar rings of 12 cells, each
// split into 2 x 2 quads. The six kite tips of the core are valence-3
// nodes: one quad each stays under 0.9. Issue 21's near-ideal share (SJ
// >= 0.9 and mid-line aspect <= 1.5) was 0.705 with 8 cells per ring.
TEST(QuadChambers, FibonacciLayersArePolarRings) {
  LocalControl c = control(SourceKind::kFacePoint, {50, 50, 0}, 0.5, 10);
  c.layer_function = LayerFunction::kFibonacci;
  c.layer_count = 6;
  auto m = testing::run(testing::sample("plate.msh"), 8.0, {c}, ElementType::kQuad);
  ASSERT_EQ(m.faces.size(), 1u);
  const FaceMesh& f = m.faces[0].mesh;
  EXPECT_EQ(m.faces[0].quality.triangles, 0u);
  EXPECT_EQ(m.faces[0].quality.inverted, 0u);
  // Issue 5's all-quad targets over the whole face.
  EXPECT_GE(m.faces[0].quality.quad.scaled_jacobian.min, 0.75);
  EXPECT_GE(m.faces[0].quality.quad.min_angle_deg.min, 50.0);
  EXPECT_LE(m.faces[0].quality.quad.max_angle_deg.max, 130.0);
  const QuadChamberStats s = quad_chamber_stats(f, 1.0);
  testing::maybe_write_svg(f, "fibonacci_quads", {38, 38}, {62, 62});
  // The fronts: the farthest chamber node on R, the layers' radii among the
  // node distances, and each quad about as long as wide.
  const Vec3 S(50, 50, 0);
  double farthest = 0, worst_aspect = 1;
  std::vector<double> distances;
  for (std::size_t e = 0; e < f.element_count(); ++e) {
    if (f.zones[e] != Zone::kChamber) continue;
    double lo = INFINITY, hi = 0;
    for (int k = 0; k < 4; ++k) {
      const Vec3& p = f.nodes[f.elements[4 * e + k]];
      const double l = (f.nodes[f.elements[4 * e + (k + 1) % 4]] - p).norm();
      lo = std::min(lo, l), hi = std::max(hi, l);
      farthest = std::max(farthest, (p - S).norm());
      distances.push_back((p - S).norm());
    }
    worst_aspect = std::max(worst_aspect, hi / lo);
  }
  std::printf("[quad chamber] fibonacci  %zu quads, SJ min %.3f, >= 0.9: %.3f, near-ideal %.3f, mid-line aspect "
              "max %.2f, longest / shortest side %.2f, farthest node %.3f, conformity %.3f; face SJ min %.3f, "
              "angles %.1f-%.1f\n",
              s.quads, s.min_sj, s.share_09, s.share_ideal, s.worst_aspect, worst_aspect, farthest,
              m.faces[0].quality.chamber.share(),
              m.faces[0].quality.quad.scaled_jacobian.min,
              m.faces[0].quality.quad.min_angle_deg.min, m.faces[0].quality.quad.max_angle_deg.max);
  EXPECT_EQ(s.quads, 264u);  // 6 kites + 5 rings of 12 cells, each 4 quads
  // The size field knows the rings (chamber_size_field.h): the chamber's
  // edges conform to it (0.07 when it still held the triangle spacing).
  EXPECT_GE(m.faces[0].quality.chamber.share(), 0.95);
  EXPECT_GE(s.share_09, 0.95);
  EXPECT_GE(s.share_ideal, 0.95);
  EXPECT_GE(s.min_sj, 0.5);
  EXPECT_LE(s.worst_aspect, 2.0);
  EXPECT_NEAR(farthest, 10.0, 1e-6);
  for (double r : {1.0, 2.0, 3.5, 6.0})
    EXPECT_TRUE(std::any_of(distances.begin(), distances.end(), [&](double d) { return std::abs(d - r) < 1e-6; }))
        << "no node on the front of radius " << r;
}

// Any Fibonacci count fits the rings (the outer front tends to aspect 2.06).
TEST(QuadChambers, FibonacciOfAnyLayerCountMeetsTheTargets) {
  for (int n : {4, 8, 12}) {
    LocalControl c = control(SourceKind::kFacePoint, {50, 50, 0}, 0.5, 10);
    c.layer_function = LayerFunction::kFibonacci;
    c.layer_count = n;
    const QuadChamberStats s = plate_quad_chamber(c);
    EXPECT_EQ(s.quads, 24u + 48u * (n - 1)) << n << " layers";  // every ring kept
    std::printf("[quad chamber] fibonacci:%d  %zu quads, >= 0.9: %.3f, near-ideal %.3f\n", n, s.quads, s.share_09,
                s.share_ideal);
    EXPECT_GE(s.share_09, 0.95) << n << " layers";
    EXPECT_GE(s.share_ideal, 0.95) << n << " layers";
    EXPECT_GE(s.min_sj, 0.5) << n << " layers";
  }
}

// About a boundary source the rings are a sector (an even cell count in
// proportion: 12 per turn about an edge point, 8 at a corner) whose sides
// are the boundary's nodes on the layer radii.
TEST(QuadChambers, FibonacciAtAnEdgePointAndACornerArePolarSectors) {
  struct Case {
    SourceKind kind;
    Vec3 at;
    std::size_t quads;
    double near_ideal;
  };
  // Half a turn: 3 kites + 5 rings of 6 cells of 30 degrees (at 4 cells of
  // 45 degrees the outer quads were too wide: 86.4 % near-ideal); a 90-degree
  // corner: 1 kite, rings of 2 cells of 45 degrees (three would leave half
  // a kite, four are too narrow for the second layer), 86.4 %.
  for (const Case& k : {Case{SourceKind::kEdgePoint, {50, 0, 0}, 132, 0.95}, Case{SourceKind::kFaceVertex, {100, 0, 0}, 44, 0.85}}) {
    LocalControl c = control(k.kind, k.at, 0.5, 10);
    c.layer_function = LayerFunction::kFibonacci;
    c.layer_count = 6;
    const QuadChamberStats s = plate_quad_chamber(c);
    std::printf("[quad chamber] fibonacci at a %s: %zu quads, SJ min %.3f, >= 0.9: %.3f, near-ideal %.3f\n",
                k.kind == SourceKind::kEdgePoint ? "edge point" : "corner", s.quads, s.min_sj, s.share_09,
                s.share_ideal);
    EXPECT_EQ(s.quads, k.quads);
    EXPECT_GE(s.share_09, 0.95);
    EXPECT_GE(s.share_ideal, k.near_ideal);
    EXPECT_GE(s.min_sj, 0.75);
  }
}

TEST(QuadChambers, LayersTwelveCellsDoNotFitTakeEightPerTurn) {
  // A parabola of s_l 1 over R 10 about a face point: in rings of twelve
  // cells its second layer's quads are too narrow for their thickness (it
  // was UNIMPLEMENTED); rings of eight fit it. Fibonacci keeps twelve, a
  // corner eight.
  LocalControl c = control(SourceKind::kFacePoint, {50, 50, 0}, 1, 10);
  c.layer_function = LayerFunction::kParabolic;
  auto layers = control_layers(c, ElementType::kQuad);
  ASSERT_TRUE(layers.ok());
  EXPECT_FALSE(check_polar_quad_fit(*layers, 2 * M_PI, kPolarQuadSectors).ok());
  EXPECT_EQ(polar_cells_per_turn(SourceKind::kFacePoint, *layers), kWideCellsPerTurn);
  LocalControl f = c;
  f.layer_function = LayerFunction::kFibonacci;
  f.layer_count = 6;
  auto fibonacci = control_layers(f, ElementType::kQuad);
  ASSERT_TRUE(fibonacci.ok());
  EXPECT_EQ(polar_cells_per_turn(SourceKind::kFacePoint, *fibonacci), kPolarQuadSectors);
  EXPECT_EQ(polar_cells_per_turn(SourceKind::kEdgePoint, *fibonacci), kPolarQuadSectors);
  EXPECT_EQ(polar_cells_per_turn(SourceKind::kFaceVertex, *fibonacci), kWideCellsPerTurn);
  ASSERT_TRUE(prepare_plate(c, ElementType::kQuad).ok());
  const QuadChamberStats s = plate_quad_chamber(c);
  std::printf("[quad chamber] parabolic in rings of eight: %zu quads, SJ min %.3f, >= 0.9: %.3f, near-ideal %.3f\n",
              s.quads, s.min_sj, s.share_09, s.share_ideal);
  EXPECT_GE(s.share_09, 0.9);
}

// Fibonacci and explicit-radius quad chambers anywhere on the plate and the
// holed plate, alone or several at once, truncated by the boundary, the
// hole and each other: every face is all quads, tiles its polygon with each
// inner edge shared by two quads, nothing inverted, no chamber quad below
// the 0.5.
TEST(QuadChambers, PseudoRandomPolarChambersKeepEveryFaceValid) {
  const Surface plate = testing::sample("plate.msh"), hole = testing::sample("plate_hole.msh");
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < testing::trial_count(24); ++trial) {
    const testing::TrialPart part = testing::trial_part(trial);
    std::vector<LocalControl> controls;
    for (int i = 0; i < 1 + trial % 3; ++i) {
      const double radius = 4 + 10 * u(rng);
      Vec3 at = testing::random_face_point([&] { return u(rng); }, part, 1.0);
      // Two face points at one place are refused (resolve_sources).
      for (const LocalControl& o : controls)
        if ((o.location - at).norm() < 1) at.y() += at.y() < part.height / 2 ? 3 : -3;
      LocalControl c = control(SourceKind::kFacePoint, at, 0.5, radius);
      if (u(rng) < 0.7) {
        c.layer_function = LayerFunction::kFibonacci;
        c.layer_count = 4 + static_cast<int>(4 * u(rng));
      } else {
        c.layer_function = LayerFunction::kExplicit;  // Fibonacci-like, ratios 1.6 to 2
        double r = radius;
        for (int k = 0; k < 5; ++k) c.layer_radii.insert(c.layer_radii.begin(), r), r /= 1.6 + 0.4 * u(rng);
      }
      controls.push_back(c);
    }
    const double global_size = 4 + 4 * u(rng);
    SCOPED_TRACE("trial " + std::to_string(trial));
    if (testing::skip_trial(trial)) continue;
    if (testing::one_trial())
      for (const auto& c : controls) {
        std::printf("at (%g, %g) radius %g, layers %d, count %d, s_g %g, radii", c.location.x(), c.location.y(),
                    c.radius, static_cast<int>(c.layer_function), c.layer_count, global_size);
        for (double r : c.layer_radii) std::printf(" %g", r);
        std::printf("\n");
      }
    const Surface& surface = part.on_hole ? hole : plate;
    auto m = testing::run(surface, global_size, controls, ElementType::kQuad);
    ASSERT_EQ(m.faces.size(), 1u);
    const FaceResult& r = m.faces[0];
    EXPECT_EQ(r.quality.triangles, 0u);
    EXPECT_EQ(r.quality.inverted, 0u);
    const FaceMesh& f = r.mesh;
    double area = 0;
    std::map<std::pair<std::int64_t, std::int64_t>, int> uses;
    for (std::size_t e = 0; e < f.element_count(); ++e) {
      const Vec3* p[4];
      for (int k = 0; k < 4; ++k) p[k] = &f.nodes[f.elements[4 * e + k]];
      area += 0.5 * ((*p[2] - *p[0]).cross(*p[3] - *p[1])).norm();
      for (int k = 0; k < 4; ++k) {
        const std::int64_t a = f.node_ids[f.elements[4 * e + k]], b = f.node_ids[f.elements[4 * e + (k + 1) % 4]];
        ++uses[{std::min(a, b), std::max(a, b)}];
      }
    }
    int once = 0, more = 0;
    for (const auto& [edge, n] : uses) once += n == 1, more += n > 2;
    EXPECT_EQ(more, 0);
    const double polygon = testing::boundary_polygon(*m.prepared, f.face_id);
    EXPECT_NEAR(area, polygon, 1e-9 * polygon);
    EXPECT_GT(once, 0);
    const QuadChamberStats s = quad_chamber_stats(f, 1.0);
    EXPECT_GE(s.min_sj, 0.5);
    if (testing::one_trial())
      for (std::size_t e = 0; e < f.element_count(); ++e) {
        if (f.zones[e] != Zone::kChamber) continue;
        std::printf("chamber quad");
        for (int k = 0; k < 4; ++k) std::printf(" %.4f %.4f", f.nodes[f.elements[4 * e + k]].x(), f.nodes[f.elements[4 * e + k]].y());
        std::printf("\n");
      }
  }
}

TEST(QuadChambers, GradedLayersPolarRingsDoNotFitAreUnimplementedNamingTheField) {
  // A ramp from 0.5 to 1.5 thick out to R = 10: the outer ring's quads would
  // be about 5 times as wide as thick.
  LocalControl c = control(SourceKind::kFacePoint, {50, 50, 0}, 0.5, 10);
  c.layer_function = LayerFunction::kRamp;
  absl::Status st = prepare_plate(c, ElementType::kQuad);
  EXPECT_EQ(st.code(), absl::StatusCode::kUnimplemented);
  EXPECT_NE(st.message().find("sizing.local_controls[0].layers"), std::string::npos) << st;
  EXPECT_NE(st.message().find("wide as thick"), std::string::npos) << st;
  // A size function from 0.5 to 2 over R = 5: the layers stay thinner than
  // the rings are wide apart (its second layer's quads 0.47 as wide as thick).
  LocalControl g = control(SourceKind::kFacePoint, {50, 50, 0}, 0.5, 5);
  g.chamber_end_size = 2;
  st = prepare_plate(g, ElementType::kQuad);
  EXPECT_EQ(st.code(), absl::StatusCode::kUnimplemented);
  EXPECT_NE(st.message().find("sizing.local_controls[0].layers / size_function"), std::string::npos) << st;
  // Fibonacci in a square zone, and at an edge source (size function).
  c.layer_function = LayerFunction::kFibonacci;
  c.layer_count = 6;
  c.shape = ChamberShape::kSquare;
  st = prepare_plate(c, ElementType::kQuad);
  EXPECT_EQ(st.code(), absl::StatusCode::kUnimplemented);
  EXPECT_NE(st.message().find("square zone"), std::string::npos) << st;
  LocalControl e = control(SourceKind::kEdgePoint, {50, 0, 0}, 0.5, 10);
  e.chamber_end_size = 2;
  EXPECT_EQ(prepare_plate(e, ElementType::kQuad).code(), absl::StatusCode::kUnimplemented);
  // Graded right triangles in a triangle face.
  c.shape = ChamberShape::kCircle;
  c.triangle_shape = TriangleShape::kRight;
  st = prepare_plate(c, ElementType::kTriangle);
  EXPECT_EQ(st.code(), absl::StatusCode::kUnimplemented);
  EXPECT_NE(st.message().find("right-triangle"), std::string::npos) << st;
}

}  // namespace
}  // namespace bicameral
