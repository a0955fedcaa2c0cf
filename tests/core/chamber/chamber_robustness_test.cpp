// Many chambers at once, near each other, the boundary and the hole: every
// face stays valid (tiles its polygon, conforms, nothing inverted) and no
// chamber element is a sliver.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "tests/core/chamber/chamber_test_support.h"

namespace bicameral {
namespace {

TEST(ChamberRobustness, PseudoRandomSourcesKeepEveryFaceValid) {
  const Surface plate = testing::sample("plate.msh"), hole = testing::sample("plate_hole.msh");
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < testing::trial_count(40); ++trial) {
    const testing::TrialPart part = testing::trial_part(trial);
    const Surface& s = part.on_hole ? hole : plate;
    const double w = part.width, h = part.height;
    std::vector<LocalControl> controls;
    const int n = 1 + trial % 4;
    for (int i = 0; i < n; ++i) {
      const double size = 0.3 + 1.2 * u(rng), radius = size * (4 + 12 * u(rng));
      const int kind = static_cast<int>(u(rng) * 3);
      // A face point within half its size of the boundary is refused (resolve_sources).
      const Vec3 at = testing::random_face_point([&] { return u(rng); }, part, size);
      LocalControl c = testing::control(SourceKind::kFacePoint, at, size, radius);
      if (kind == 1) {  // a corner
        c.kind = SourceKind::kFaceVertex;
        c.location = Vec3(u(rng) < 0.5 ? 0 : w, u(rng) < 0.5 ? 0 : h, 0);
      } else if (kind == 2) {  // a point inside a straight edge
        c.kind = SourceKind::kEdgePoint;
        c.location = Vec3(0.1 * w + 0.8 * w * u(rng), u(rng) < 0.5 ? 0 : h, 0);
      }
      if (u(rng) < 0.2) c.chamber_end_size = size * (0.5 + 2 * u(rng));
      if (kind == 0 && u(rng) < 0.25) {  // layers as polar rows (chamber_layers.h)
        c.chamber_end_size = 0;
        c.layer_function = LayerFunction::kFibonacci;
        c.layer_count = 4 + static_cast<int>(4 * u(rng));
      }
      // Two face points at one place are refused (resolve_sources).
      for (const LocalControl& o : controls)
        if (o.kind == SourceKind::kFacePoint && c.kind == SourceKind::kFacePoint && (o.location - c.location).norm() < 2)
          c.location.y() += c.location.y() < h / 2 ? 3 : -3;
      controls.push_back(c);
    }
    const double global_size = 4 + 4 * u(rng);
    SCOPED_TRACE("trial " + std::to_string(trial));
    if (testing::skip_trial(trial)) continue;
    if (testing::one_trial())
      for (const auto& c : controls)
        std::printf("kind %d at (%g, %g) size %g radius %g end %g, s_g %g\n", static_cast<int>(c.kind), c.location.x(),
                    c.location.y(), c.local_size, c.radius, c.chamber_end_size, global_size);
    auto m = testing::run(s, global_size, controls);
    ASSERT_EQ(m.faces.size(), 1u);
    testing::expect_valid_face(*m.prepared, m.faces[0]);
    const FaceMesh& f = m.faces[0].mesh;
    for (std::size_t e = 0; e < f.element_count(); ++e)
      if (f.zones[e] == Zone::kChamber) {
        EXPECT_GE(testing::min_angle(f, e), 20.0) << "chamber element " << e;
      }
  }
}

}  // namespace
}  // namespace bicameral
