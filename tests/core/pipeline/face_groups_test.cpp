// Output faces made of several topology faces (mesh_group.h): a closed face
// cut into pieces and sewn back with no trace of the cut, a creased face
// whose panels share the crease, a narrow face merged with a neighbour and
// split back by face id; face jobs and re-measuring by id.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/io/read_surface.h"
#include "core/pipeline/mesh_surface.h"
#include "core/quality/triangle_metrics.h"

namespace bicameral {
namespace {

struct GroupRun {
  std::shared_ptr<const PreparedSurface> prepared;
  std::vector<FaceResult> faces;  // by id
};

GroupRun mesh_cad(const std::string& name, double size, ElementType element = ElementType::kTriangle,
             double tolerance = 0, const MeshOptions& options = {}) {
  auto surface = read_surface_file(std::string(BICAMERAL_TEST_DATA) + "/cad/" + name);
  EXPECT_TRUE(surface.ok()) << surface.status();
  SizingRequest sizing;
  sizing.global_size = size;
  sizing.element_type = element;
  sizing.small_feature_tolerance = tolerance;
  auto prepared = prepare_surface(*surface, sizing, options, PipelineLimits{});
  EXPECT_TRUE(prepared.ok()) << prepared.status();
  GroupRun out{*prepared, {}};
  if (!prepared.ok()) return out;
  absl::Status st = mesh_all_faces(**prepared, 2, nullptr, [&](FaceResult&& f) { out.faces.push_back(std::move(f)); });
  EXPECT_TRUE(st.ok()) << st;
  std::sort(out.faces.begin(), out.faces.end(),
            [](const FaceResult& a, const FaceResult& b) { return a.mesh.face_id < b.mesh.face_id; });
  return out;
}

// Element sides by global node ids: each side of a closed, sewn surface is
// used once in each direction.
std::map<std::pair<std::int64_t, std::int64_t>, int> directed_sides(const FaceMesh& m) {
  std::map<std::pair<std::int64_t, std::int64_t>, int> sides;
  const int k = m.nodes_per_element();
  for (std::size_t e = 0; e < m.element_count(); ++e)
    for (int i = 0; i < k; ++i)
      ++sides[{m.node_ids[m.elements[e * k + i]], m.node_ids[m.elements[e * k + (i + 1) % k]]}];
  return sides;
}

void expect_closed(const FaceMesh& m, int euler) {
  const auto sides = directed_sides(m);
  for (const auto& [side, count] : sides) {
    EXPECT_EQ(count, 1) << "side " << side.first << "-" << side.second << " used " << count << " times";
    EXPECT_EQ(sides.count({side.second, side.first}), 1u) << "side " << side.first << "-" << side.second << " is open";
  }
  std::set<std::int64_t> ids(m.node_ids.begin(), m.node_ids.end());
  EXPECT_EQ(ids.size(), m.node_ids.size()) << "a node twice";
  const long long v = static_cast<long long>(m.nodes.size()), e = static_cast<long long>(sides.size() / 2),
                  f = static_cast<long long>(m.element_count());
  EXPECT_EQ(v - e + f, euler);
}

// Smallest angle (degrees) of each element, and whether it touches a node of the cut.
struct AngleSplit {
  double seam_min = 180, seam_mean = 0, all_min = 180, all_mean = 0;
  int seam_elements = 0;
};

AngleSplit seam_angles(const PreparedSurface& p, const FaceMesh& m) {
  std::set<std::int64_t> seam;
  for (std::size_t e = 0; e < p.topology.edges.size(); ++e)
    if (p.topology.edges[e].seam) seam.insert(p.boundary.edges[e].node_ids.begin(), p.boundary.edges[e].node_ids.end());
  AngleSplit out;
  for (std::size_t e = 0; e < m.element_count(); ++e) {
    const int* v = &m.elements[3 * e];
    const double a = triangle_metrics(m.nodes[v[0]], m.nodes[v[1]], m.nodes[v[2]], Vec3::Zero()).min_angle_deg;
    bool at_seam = false;
    for (int i = 0; i < 3; ++i) at_seam = at_seam || seam.count(m.node_ids[v[i]]);
    out.all_min = std::min(out.all_min, a), out.all_mean += a;
    if (at_seam) out.seam_min = std::min(out.seam_min, a), out.seam_mean += a, ++out.seam_elements;
  }
  out.all_mean /= static_cast<double>(m.element_count());
  out.seam_mean /= std::max(1, out.seam_elements);
  return out;
}

TEST(ClosedFaceMeshes, TheSphereIsOneSewnFaceAndItsSeamDoesNotShow) {
  const GroupRun run = mesh_cad("sphere.msh", 4);
  ASSERT_EQ(run.faces.size(), 1u);
  const FaceResult& f = run.faces[0];
  EXPECT_EQ(f.mesh.face_id, 1);
  EXPECT_EQ(f.quality.inverted, 0u);
  EXPECT_TRUE(f.curved);
  expect_closed(f.mesh, 2);
  // On the sphere the input samples (its 16 chords per circle sag up to
  // 10 (1 - cos(pi / 16)) = 0.19 inside it), the seam's nodes as well.
  double off = 0;
  for (const Vec3& p : f.mesh.nodes) off = std::max(off, std::abs(p.norm() - 10));
  EXPECT_LT(off, 0.05);
  const AngleSplit a = seam_angles(*run.prepared, f.mesh);
  std::cout << "sphere at 4: " << f.mesh.element_count() << " triangles; elements at the cut " << a.seam_elements
            << " min/mean " << a.seam_min << "/" << a.seam_mean << ", all " << a.all_min << "/" << a.all_mean << "\n";
  ASSERT_GT(a.seam_elements, 20);
  EXPECT_GE(a.seam_min, 40.0);
  EXPECT_GE(a.seam_mean, a.all_mean - 2.0);
  EXPECT_LT(f.fidelity.max_node_distance, 0.19 + 1e-9);  // off the facets by their sag at most
  EXPECT_LT(f.fidelity.max_vertex_distance_relative, 0.02);  // the chords' sag at size 4 on radius 10
}

TEST(ClosedFaceMeshes, TheTorusIsOneSewnFaceOfGenusOne) {
  const GroupRun run = mesh_cad("torus.msh", 2);
  ASSERT_EQ(run.faces.size(), 1u);
  const FaceResult& f = run.faces[0];
  EXPECT_EQ(f.quality.inverted, 0u);
  expect_closed(f.mesh, 0);
  const AngleSplit a = seam_angles(*run.prepared, f.mesh);
  std::cout << "torus at 2: " << f.mesh.element_count() << " triangles; elements at the cuts " << a.seam_elements
            << " min/mean " << a.seam_min << "/" << a.seam_mean << ", all " << a.all_min << "/" << a.all_mean << "\n";
  EXPECT_GE(a.seam_min, 35.0);
  EXPECT_GE(a.seam_mean, a.all_mean - 2.0);
  EXPECT_GE(f.quality.far_field.conforming, 0.9 * f.quality.far_field.edges);
}

TEST(ClosedFaceMeshes, QuadSpheresAndToriAreAllQuadsAndClosed) {
  for (const auto& [name, size, euler] : {std::tuple{"sphere.msh", 4.0, 2}, std::tuple{"torus.msh", 2.0, 0}}) {
    const GroupRun run = mesh_cad(name, size, ElementType::kQuad);
    ASSERT_EQ(run.faces.size(), 1u) << name;
    const FaceResult& f = run.faces[0];
    EXPECT_EQ(f.mesh.element_type, ElementType::kQuad);
    EXPECT_EQ(f.quality.inverted, 0u) << name;
    EXPECT_GE(f.quality.quad.scaled_jacobian.min, 0.3) << name;
    expect_closed(f.mesh, euler);
  }
}

TEST(ClosedFaceMeshes, WithoutSmoothingTheSewnFaceIsStillClosed) {
  MeshOptions options;
  options.smoothing = false;
  const GroupRun run = mesh_cad("sphere.msh", 4, ElementType::kTriangle, 0, options);
  ASSERT_EQ(run.faces.size(), 1u);
  expect_closed(run.faces[0].mesh, 2);
}

TEST(CreasedFaceMeshes, TheBentSheetIsOneFaceAndNoElementCrossesACrease) {
  const GroupRun run = mesh_cad("bent_sheet_one_tag.msh", 4);
  ASSERT_EQ(run.faces.size(), 1u);
  const FaceMesh& m = run.faces[0].mesh;
  EXPECT_EQ(run.faces[0].quality.inverted, 0u);
  EXPECT_GE(run.faces[0].quality.triangle.min_angle_deg.min, 35.0);
  // The panels' planes: floor z = 0, wall y = 0, flange (y - 30) + z = 0
  // (make_cad_samples.py); every input node lies on one of them.
  for (const Vec3& p : run.prepared->surface.nodes)
    ASSERT_TRUE(std::abs(p.z()) < 1e-6 || std::abs(p.y()) < 1e-6 || std::abs(p.y() - 30 + p.z()) < 1e-6)
        << p.transpose();
  int on_crease = 0;
  for (std::size_t e = 0; e < m.element_count(); ++e) {
    std::set<int> common = {0, 1, 2};
    for (int i = 0; i < 3; ++i) {
      const Vec3& p = m.nodes[m.elements[3 * e + i]];
      std::set<int> here;
      for (int k : {0, 1, 2}) {
        if (k == 0 && std::abs(p.z()) < 1e-6) here.insert(0);
        if (k == 1 && std::abs(p.y()) < 1e-6) here.insert(1);
        if (k == 2 && std::abs(p.y() - 30 + p.z()) < 1e-6) here.insert(2);
      }
      std::set<int> both;
      std::set_intersection(common.begin(), common.end(), here.begin(), here.end(), std::inserter(both, both.end()));
      common = both;
    }
    EXPECT_FALSE(common.empty()) << "element " << e << " lies across a crease";
  }
  for (const Vec3& p : m.nodes) on_crease += std::abs(p.z()) < 1e-6 && (std::abs(p.y()) < 1e-6 || std::abs(p.y() - 30) < 1e-6);
  EXPECT_GE(on_crease, 2 * (60 / 4 + 1));  // both 60 long creases carry nodes at about the size
}

// x ranges of the corpus plate's faces 1..5.
int narrow_face_at(double x) {
  const double ends[] = {40, 40.3, 70.3, 71.1, 91.1};
  for (int i = 0; i < 5; ++i)
    if (x <= ends[i] + 1e-9) return i + 1;
  return -1;
}

TEST(NarrowFaceMeshes, TheMergedStripKeepsItsIdOnTheElementsOverItAndNoSliver) {
  const GroupRun run = mesh_cad("narrow_faces.msh", 4, ElementType::kTriangle, 0.5);
  ASSERT_EQ(run.faces.size(), 5u);  // one mesh per input face id, merged or not
  std::set<std::int64_t> nodes;
  std::uint64_t elements = 0;
  for (const FaceResult& f : run.faces) {
    const FaceMesh& m = f.mesh;
    for (std::size_t e = 0; e < m.element_count(); ++e) {
      const Vec3 c = (m.nodes[m.elements[3 * e]] + m.nodes[m.elements[3 * e + 1]] + m.nodes[m.elements[3 * e + 2]]) / 3.0;
      EXPECT_EQ(narrow_face_at(c.x()), m.face_id) << "an element of face " << m.face_id << " over x " << c.x();
    }
    if (m.face_id <= 2 && m.element_count() > 0) {
      EXPECT_GE(f.quality.triangle.min_angle_deg.min, 30.0) << m.face_id;
    }
    nodes.insert(m.node_ids.begin(), m.node_ids.end());
    elements += m.element_count();
  }
  // The merged face and its neighbour share nodes along the split: counted once.
  SummaryBuilder summary(run.prepared->boundary.node_count);
  for (const FaceResult& f : run.faces) summary.add(f);
  const SurfaceSummary total = summary.finish(0);
  EXPECT_EQ(total.nodes, nodes.size());
  EXPECT_EQ(total.elements, elements);
  EXPECT_EQ(total.faces, 5);
}

// A control that names the strip merged into its neighbour by id lands on the
// merged face: it was "not a face id" while only TopoFace::id was compared.
TEST(NarrowFaceMeshes, AControlNamingTheMergedStripsIdIsOnTheMergedFace) {
  auto surface = read_surface_file(std::string(BICAMERAL_TEST_DATA) + "/cad/narrow_faces.msh");
  ASSERT_TRUE(surface.ok()) << surface.status();
  int accepted = 0;
  for (double x : {20.0, 55.0}) {  // inside face 1 and face 3: the strip (id 2) joined one of them
    SizingRequest sizing;
    sizing.global_size = 4;
    sizing.small_feature_tolerance = 0.5;
    LocalControl c;
    c.location = Vec3(x, 15, 0);
    c.topology_ref = 2;
    c.local_size = 1;
    c.radius = 3;
    sizing.local_controls.push_back(c);
    auto prepared = prepare_surface(*surface, sizing, {}, PipelineLimits{});
    if (prepared.ok()) {
      ++accepted;
      const SourcePoint& src = (*prepared)->virtual_geometry.sources.at(0);
      EXPECT_LT((src.position - c.location).norm(), 1e-9);
      const TopoFace& face = (*prepared)->topology.faces.at(src.face);
      EXPECT_NE(face.id, 2);  // the neighbour's id names the merged face
      int chamber = 0;
      absl::Status st = mesh_all_faces(**prepared, 1, nullptr, [&](FaceResult&& f) {
        chamber += static_cast<int>(f.quality.chamber_elements);
      });
      EXPECT_TRUE(st.ok()) << st;
      EXPECT_GT(chamber, 0);
    } else {
      EXPECT_EQ(prepared.status().code(), absl::StatusCode::kInvalidArgument);
      EXPECT_EQ(prepared.status().message().find("is not a face id"), std::string::npos) << prepared.status();
    }
  }
  EXPECT_EQ(accepted, 1);
}

TEST(FaceGroupJobs, AJobNamingOneFaceOfAGroupGetsThatFaceAsTheWholeMeshesIt) {
  auto surface = read_surface_file(std::string(BICAMERAL_TEST_DATA) + "/cad/narrow_faces.msh");
  ASSERT_TRUE(surface.ok());
  SizingRequest sizing;
  sizing.global_size = 4;
  sizing.small_feature_tolerance = 0.5;
  auto whole = prepare_surface(*surface, sizing, {}, PipelineLimits{});
  ASSERT_TRUE(whole.ok()) << whole.status();
  FaceJob job{{1}, (*whole)->boundary};
  auto part = prepare_surface(*surface, sizing, {}, PipelineLimits{}, nullptr, &job);
  ASSERT_TRUE(part.ok()) << part.status();
  EXPECT_EQ((*part)->face_ids_to_mesh, std::vector<int>{1});
  ASSERT_EQ((*part)->groups_to_mesh.size(), 1u);
  auto from_job = mesh_group(**part, (*part)->groups_to_mesh[0]);
  ASSERT_TRUE(from_job.ok()) << from_job.status();
  ASSERT_EQ(from_job->size(), 1u);  // face 2 of the group is not this job's
  auto from_whole = mesh_group(**whole, (*part)->groups_to_mesh[0]);
  ASSERT_TRUE(from_whole.ok());
  ASSERT_EQ(from_whole->size(), 2u);
  const FaceMesh& a = from_job->front().mesh;
  const FaceMesh& b = from_whole->front().mesh;
  EXPECT_EQ(a.face_id, 1);
  EXPECT_EQ(a.node_ids, b.node_ids);
  EXPECT_EQ(a.elements, b.elements);
  EXPECT_EQ(a.nodes, b.nodes);
  // Re-measured by id (a fan-out client), the statistics are the server's.
  for (const FaceResult& f : *from_whole) {
    auto measured = measure_face(**whole, f.mesh);
    ASSERT_TRUE(measured.ok()) << measured.status();
    EXPECT_EQ(measured->quality.elements, f.quality.elements);
    EXPECT_EQ(measured->quality.triangle.min_angle_deg.mean, f.quality.triangle.min_angle_deg.mean);
    EXPECT_EQ(measured->quality.far_field.conforming, f.quality.far_field.conforming);
    EXPECT_EQ(measured->shares_interior_nodes, f.shares_interior_nodes);
  }
  FaceMesh unknown;
  unknown.face_id = 99;
  EXPECT_EQ(measure_face(**whole, unknown).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(FaceGroupJobs, ASewnSphereReMeasuresToTheSameStatistics) {
  const GroupRun run = mesh_cad("sphere.msh", 4);
  ASSERT_EQ(run.faces.size(), 1u);
  auto measured = measure_face(*run.prepared, run.faces[0].mesh);
  ASSERT_TRUE(measured.ok()) << measured.status();
  EXPECT_EQ(measured->quality.triangle.min_angle_deg.mean, run.faces[0].quality.triangle.min_angle_deg.mean);
  EXPECT_EQ(measured->curved, run.faces[0].curved);
  EXPECT_EQ(measured->fidelity.max_vertex_distance, run.faces[0].fidelity.max_vertex_distance);
  EXPECT_EQ(measured->fidelity.mean_area_distortion, run.faces[0].fidelity.mean_area_distortion);
}

}  // namespace
}  // namespace bicameral
