// Face digests (face_fingerprint.h): after an edit, a face whose digest did
// not change meshes to the same elements on the same nodes as before (its
// boundary node ids renumbered edge by edge), and the faces an edit reaches
// change digest.
#include <gtest/gtest.h>

#include "absl/container/flat_hash_map.h"
#include "core/io/read_surface.h"
#include "core/pipeline/face_fingerprint.h"
#include "core/pipeline/mesh_face.h"
#include "tests/core/chamber/chamber_test_support.h"

namespace bicameral {
namespace {

// The box 60 x 40 x 20: faces 1 (x = 0), 2 (x = 60), 3 (y = 0), 4 (y = 40),
// 5 (z = 0), 6 (z = 20).
Surface box() {
  auto surface = read_surface_file(std::string(BICAMERAL_TEST_DATA) + "/box.msh");
  EXPECT_TRUE(surface.ok()) << surface.status();
  return *surface;
}

std::shared_ptr<const PreparedSurface> prepare(const Surface& s, const std::vector<LocalControl>& controls,
                                               double global_size = 4) {
  SizingRequest sizing;
  sizing.global_size = global_size;
  sizing.local_controls = controls;
  auto p = prepare_surface(s, sizing, {}, PipelineLimits{});
  EXPECT_TRUE(p.ok()) << p.status();
  return p.ok() ? *p : nullptr;
}

// Old boundary id → new one, for edges with the same node count.
absl::flat_hash_map<std::int64_t, std::int64_t> renumbering(const PreparedSurface& a, const PreparedSurface& b) {
  absl::flat_hash_map<std::int64_t, std::int64_t> map;
  for (std::size_t e = 0; e < a.boundary.edges.size(); ++e) {
    const auto& from = a.boundary.edges[e].node_ids;
    const auto& to = b.boundary.edges[e].node_ids;
    if (from.size() != to.size()) continue;
    for (std::size_t i = 0; i < from.size(); ++i) map[from[i]] = to[i];
  }
  return map;
}

struct Outcome {
  int kept = 0, changed = 0;
  std::vector<int> changed_ids;
};

// Every face with an unchanged digest must mesh the same after the edit.
Outcome expect_kept_faces_identical(const PreparedSurface& before, const PreparedSurface& after) {
  const auto da = face_fingerprints(before), db = face_fingerprints(after);
  EXPECT_EQ(da.size(), before.topology.faces.size());
  const auto map = renumbering(before, after);
  Outcome out;
  for (std::size_t f = 0; f < da.size(); ++f) {
    if (da[f] != db[f]) {
      ++out.changed;
      out.changed_ids.push_back(before.topology.faces[f].id);
      continue;
    }
    ++out.kept;
    auto a = mesh_face(before, static_cast<int>(f));
    auto b = mesh_face(after, static_cast<int>(f));
    EXPECT_TRUE(a.ok() && b.ok());
    if (!a.ok() || !b.ok()) continue;
    EXPECT_EQ(a->mesh.elements, b->mesh.elements) << "face " << a->mesh.face_id;
    EXPECT_EQ(a->mesh.zones, b->mesh.zones);
    EXPECT_EQ(a->mesh.nodes, b->mesh.nodes);
    EXPECT_EQ(a->mesh.node_ids.size(), b->mesh.node_ids.size());
    if (a->mesh.node_ids.size() != b->mesh.node_ids.size()) continue;
    for (std::size_t i = 0; i < a->mesh.node_ids.size(); ++i) {
      std::int64_t id = a->mesh.node_ids[i];
      if (id < before.boundary.node_count) {
        const auto it = map.find(id);
        EXPECT_NE(it, map.end()) << "face " << a->mesh.face_id << ": a kept face's boundary node on a changed edge";
        if (it == map.end()) break;
        id = it->second;
      }
      EXPECT_EQ(id, b->mesh.node_ids[i]);
    }
  }
  return out;
}

TEST(FaceFingerprint, ResizingAControlKeepsTheFacesItsLawDoesNotReach) {
  const Surface s = box();
  const auto before = prepare(s, {testing::control(SourceKind::kFacePoint, Vec3(30, 20, 0), 1.0, 3)});
  const auto after = prepare(s, {testing::control(SourceKind::kFacePoint, Vec3(30, 20, 0), 0.6, 3)});
  ASSERT_TRUE(before && after);
  const Outcome o = expect_kept_faces_identical(*before, *after);
  // The source is on face 5 (z = 0), 30 from faces 1 and 2: far past its reach.
  EXPECT_GE(o.kept, 2);
  EXPECT_NE(std::find(o.changed_ids.begin(), o.changed_ids.end(), 5), o.changed_ids.end());
}

TEST(FaceFingerprint, MovingAControlAlongAnEdgeChangesTheFacesOfBothPlaces) {
  const Surface s = box();
  const auto before = prepare(s, {testing::control(SourceKind::kEdgePoint, Vec3(10, 0, 0), 0.5, 2)});
  const auto after = prepare(s, {testing::control(SourceKind::kEdgePoint, Vec3(14, 0, 0), 0.5, 2)});
  ASSERT_TRUE(before && after);
  const Outcome o = expect_kept_faces_identical(*before, *after);
  // The edge y = 0, z = 0 bounds faces 3 and 5; x = 60 (face 2) is 46 away.
  for (int id : {3, 5}) EXPECT_NE(std::find(o.changed_ids.begin(), o.changed_ids.end(), id), o.changed_ids.end()) << id;
  EXPECT_GE(o.kept, 1);
}

TEST(FaceFingerprint, AGlobalChangeChangesEveryFace) {
  const Surface s = box();
  const auto before = prepare(s, {}, 4), after = prepare(s, {}, 5);
  ASSERT_TRUE(before && after);
  const auto da = face_fingerprints(*before), db = face_fingerprints(*after);
  for (std::size_t f = 0; f < da.size(); ++f) EXPECT_NE(da[f], db[f]) << "face " << f;
  // The same request twice: the same digests.
  EXPECT_EQ(face_fingerprints(*prepare(s, {}, 4)), da);
}

// The geometric sizes follow curvature_segments and min_size: a face meshed
// at other ones must not be kept (the box is flat, so its meshes would not
// move, but the digest cannot know that without the sizes).
TEST(FaceFingerprint, GeometricSizingSettingsChangeEveryFace) {
  const Surface s = box();
  SizingRequest sizing;
  sizing.global_size = 4;
  const auto digests = [&](int segments, double min_size) {
    SizingRequest r = sizing;
    r.curvature_segments = segments;
    r.min_size = min_size;
    auto p = prepare_surface(s, r, {}, PipelineLimits{});
    EXPECT_TRUE(p.ok()) << p.status();
    return face_fingerprints(**p);
  };
  const auto base = digests(16, 0);
  for (const auto& other : {digests(0, 0), digests(24, 0), digests(16, 0.5)})
    for (std::size_t f = 0; f < base.size(); ++f) EXPECT_NE(base[f], other[f]) << "face " << f;
  EXPECT_EQ(digests(16, 0), base);
}

TEST(FaceFingerprint, AddingAControlChangesOnlyTheFacesNearIt) {
  const Surface s = box();
  const auto before = prepare(s, {});
  const auto after = prepare(s, {testing::control(SourceKind::kFaceVertex, Vec3(0, 0, 0), 0.5, 2)});
  ASSERT_TRUE(before && after);
  const Outcome o = expect_kept_faces_identical(*before, *after);
  // The corner (0, 0, 0) is on faces 1, 3 and 5; face 2 (x = 60) is far.
  EXPECT_EQ(o.changed_ids, (std::vector<int>{1, 3, 5}));
  EXPECT_EQ(o.kept, 3);
}


// One digest per output face id. A lone face keeps its own digest; the cut
// sphere's one id hashes both its pieces; a strip merged into its neighbour
// shares that face's digest.
TEST(FaceFingerprint, OneDigestPerOutputFaceIdOverItsGroup) {
  const auto cad = [](const std::string& name, double tolerance) {
    auto surface = read_surface_file(std::string(BICAMERAL_TEST_DATA) + "/cad/" + name);
    EXPECT_TRUE(surface.ok()) << surface.status();
    SizingRequest sizing;
    sizing.global_size = 4;
    sizing.small_feature_tolerance = tolerance;
    auto prepared = prepare_surface(*surface, sizing, {}, PipelineLimits{});
    EXPECT_TRUE(prepared.ok()) << prepared.status();
    return *prepared;
  };
  const auto boxed = prepare(box(), {});
  const auto box_ids = face_id_fingerprints(*boxed);
  const auto box_faces = face_fingerprints(*boxed);
  ASSERT_EQ(box_ids.size(), box_faces.size());
  for (std::size_t f = 0; f < box_faces.size(); ++f) {
    EXPECT_EQ(box_ids[f].first, boxed->topology.faces[f].id);
    EXPECT_EQ(box_ids[f].second, box_faces[f]);
  }
  const auto sphere = cad("sphere.msh", 0);
  ASSERT_EQ(sphere->topology.faces.size(), 2u);  // the two pieces of the cut
  const auto sphere_ids = face_id_fingerprints(*sphere);
  const auto pieces = face_fingerprints(*sphere);
  ASSERT_EQ(sphere_ids.size(), 1u);
  EXPECT_NE(sphere_ids[0].second, pieces[0]);
  EXPECT_NE(sphere_ids[0].second, pieces[1]);
  const auto narrow = face_id_fingerprints(*cad("narrow_faces.msh", 0.5));
  ASSERT_EQ(narrow.size(), 5u);
  EXPECT_TRUE(narrow[1].second == narrow[0].second || narrow[1].second == narrow[2].second);  // id 2 merged
}

}  // namespace
}  // namespace bicameral
