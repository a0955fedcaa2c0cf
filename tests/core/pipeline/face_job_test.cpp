// Face jobs (scale-out): faces meshed on a boundary given by another
// prepare_surface are the faces that prepare_surface's own boundary gives,
// node for node; a given boundary this surface could not have is refused
// naming the field; measure_face gives a mesh the statistics mesh_face did.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/io/read_surface.h"
#include "core/pipeline/mesh_face.h"
#include "core/pipeline/mesh_surface.h"
#include "tests/core/chamber/chamber_test_support.h"

namespace bicameral {
namespace {

using ::testing::HasSubstr;

struct Case {
  Surface surface;
  SizingRequest sizing;
  std::shared_ptr<const PreparedSurface> whole;  // every face, its own boundary
};

// The box (6 faces, every edge shared) with chambers at a corner shared by
// three faces and on an edge shared by two.
Case box_case(ElementType element = ElementType::kTriangle) {
  auto surface = read_surface_file(std::string(BICAMERAL_TEST_DATA) + "/box.msh");
  EXPECT_TRUE(surface.ok()) << surface.status();
  Case c;
  c.surface = *surface;
  c.sizing.global_size = 4;
  c.sizing.element_type = element;
  c.sizing.local_controls = {testing::control(SourceKind::kFaceVertex, Vec3(0, 0, 0), 0.5, 4),
                             testing::control(SourceKind::kEdgePoint, Vec3(0, 20, 0), 0.5, 3)};
  auto whole = prepare_surface(c.surface, c.sizing, {}, PipelineLimits{});
  EXPECT_TRUE(whole.ok()) << whole.status();
  c.whole = *whole;
  return c;
}

absl::StatusOr<std::shared_ptr<const PreparedSurface>> prepare_job(const Case& c, const FaceJob& job) {
  return prepare_surface(c.surface, c.sizing, {}, PipelineLimits{}, nullptr, &job);
}

FaceJob job_of(const Case& c, std::vector<int> face_ids) { return FaceJob{std::move(face_ids), c.whole->boundary}; }

void expect_same_mesh(const FaceMesh& a, const FaceMesh& b) {
  EXPECT_EQ(a.face_id, b.face_id);
  EXPECT_EQ(a.node_ids, b.node_ids);
  EXPECT_EQ(a.elements, b.elements);
  EXPECT_EQ(a.zones, b.zones);
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i) EXPECT_EQ(a.nodes[i], b.nodes[i]) << "node " << i;
}

void expect_jobs_remesh_the_whole(ElementType element) {
  const Case c = box_case(element);
  ASSERT_TRUE(c.whole);
  ASSERT_EQ(c.whole->topology.faces.size(), 6u);
  // Two shares, as two replicas would get them, faces named out of order.
  const std::vector<std::vector<int>> shares = {{c.whole->topology.faces[4].id, c.whole->topology.faces[0].id},
                                                {c.whole->topology.faces[1].id, c.whole->topology.faces[2].id,
                                                 c.whole->topology.faces[3].id, c.whole->topology.faces[5].id}};
  std::size_t meshed = 0;
  std::uint64_t chamber_elements = 0;
  for (const auto& share : shares) {
    auto job = prepare_job(c, job_of(c, share));
    ASSERT_TRUE(job.ok()) << job.status();
    ASSERT_EQ((*job)->face_ids_to_mesh.size(), share.size());
    for (int g : (*job)->groups_to_mesh) {
      auto from_job = mesh_group(**job, g);
      auto from_whole = mesh_group(*c.whole, g);
      ASSERT_TRUE(from_job.ok()) << from_job.status();
      ASSERT_TRUE(from_whole.ok()) << from_whole.status();
      ASSERT_EQ(from_job->size(), 1u);
      ASSERT_EQ(from_whole->size(), 1u);
      expect_same_mesh(from_job->front().mesh, from_whole->front().mesh);
      chamber_elements += from_job->front().quality.chamber_elements;
      ++meshed;
    }
  }
  EXPECT_EQ(meshed, 6u);
  EXPECT_GT(chamber_elements, 0u) << "the controls made no chamber: the case tests less than it says";
}

TEST(FaceJob, TriangleFacesOnAGivenBoundaryAreTheWholeSurfacesFaces) {
  expect_jobs_remesh_the_whole(ElementType::kTriangle);
}

TEST(FaceJob, QuadFacesOnAGivenBoundaryAreTheWholeSurfacesFaces) { expect_jobs_remesh_the_whole(ElementType::kQuad); }

TEST(FaceJob, DiscretizeOnlyMeshesNoFaceButKeepsTheBoundary) {
  const Case c = box_case();
  MeshOptions options;
  options.discretize_only = true;
  auto p = prepare_surface(c.surface, c.sizing, options, PipelineLimits{});
  ASSERT_TRUE(p.ok()) << p.status();
  EXPECT_TRUE((*p)->face_ids_to_mesh.empty());
  EXPECT_TRUE((*p)->groups_to_mesh.empty());
  EXPECT_EQ((*p)->boundary.node_count, c.whole->boundary.node_count);
  EXPECT_EQ((*p)->estimated_elements, c.whole->estimated_elements);
  bool called = false;
  EXPECT_TRUE(mesh_all_faces(**p, 1, nullptr, [&](FaceResult&&) { called = true; }).ok());
  EXPECT_FALSE(called);
}

// The message of a job whose boundary `edit` changed.
std::string refusal(const Case& c, const std::function<void(FaceJob&)>& edit) {
  FaceJob job = job_of(c, {c.whole->topology.faces[0].id});
  edit(job);
  auto p = prepare_job(c, job);
  EXPECT_EQ(p.status().code(), absl::StatusCode::kInvalidArgument) << p.status();
  return std::string(p.status().message());
}

// An edge with interior nodes, for the edits below.
std::size_t edge_with_nodes(const FaceJob& job, std::size_t min_nodes = 4) {
  for (std::size_t e = 0; e < job.boundary.edges.size(); ++e)
    if (job.boundary.edges[e].node_ids.size() >= min_nodes) return e;
  ADD_FAILURE() << "no edge with " << min_nodes << " nodes";
  return 0;
}

TEST(FaceJob, ABoundaryTheSurfaceCannotHaveIsRefusedNamingTheField) {
  const Case c = box_case();
  const FaceJob probe = job_of(c, {});
  const std::size_t e = edge_with_nodes(probe);
  const std::string at = "face_job.edges[" + std::to_string(e) + "]";
  EXPECT_THAT(refusal(c, [](FaceJob& j) { j.face_ids = {999}; }),
              HasSubstr("face_job.face_ids[0] = 999: the surface has no such face"));
  EXPECT_THAT(refusal(c, [](FaceJob& j) { j.face_ids.push_back(j.face_ids[0]); }),
              HasSubstr("face_job.face_ids[1]"));
  EXPECT_THAT(refusal(c, [](FaceJob& j) { j.face_ids.clear(); }), HasSubstr("face_job.face_ids is empty"));
  EXPECT_THAT(refusal(c, [](FaceJob& j) { j.boundary.edges.pop_back(); }), HasSubstr("face_job.edges has 11 edges"));
  // A node moved off the edge by 1e-3 (the box is 60 long).
  EXPECT_THAT(refusal(c, [&](FaceJob& j) { j.boundary.edges[e].points[2].x() += 1e-3; }),
              HasSubstr(at + ".coordinates[2] is 0.001 away from the edge"));
  // Nodes along the edge but not at their arc lengths.
  EXPECT_THAT(refusal(c, [&](FaceJob& j) { j.boundary.edges[e].arc[2] += 0.5; }), HasSubstr(at + ".coordinates[2]"));
  // Two nodes swapped, each still at its own arc length: out of order.
  EXPECT_THAT(refusal(c,
                      [&](FaceJob& j) {
                        EdgeDiscretization& d = j.boundary.edges[e];
                        std::swap(d.arc[1], d.arc[2]);
                        std::swap(d.points[1], d.points[2]);
                      }),
              HasSubstr(at + ".arc_lengths[2]"));
  EXPECT_THAT(refusal(c, [&](FaceJob& j) { j.boundary.edges[e].node_ids[2] = j.boundary.edges[e].node_ids[1]; }),
              HasSubstr("is used twice"));
  EXPECT_THAT(refusal(c, [&](FaceJob& j) { j.boundary.edges[e].node_ids.front() += 1; }),
              HasSubstr(at + ".node_ids runs from"));
  EXPECT_THAT(refusal(c, [&](FaceJob& j) { j.boundary.edges[e].target[1] = -1; }),
              HasSubstr(at + ".target_sizes[1] must be finite and > 0"));
  EXPECT_THAT(refusal(c, [&](FaceJob& j) { j.boundary.node_count += 1; }),
              HasSubstr("face_job.boundary_node_count"));
  EXPECT_THAT(refusal(c, [&](FaceJob& j) { j.boundary.edges[e].target.pop_back(); }),
              HasSubstr(at + ".target_sizes has"));
  // A node dropped (the rest renumbered so only the edge itself is wrong):
  // the edge keeps its shape but no longer has a node on its virtual vertex,
  // or an even count for quads; either way it is not this request's edge.
  const Case quads = box_case(ElementType::kQuad);
  FaceJob odd = job_of(quads, {quads.whole->topology.faces[0].id});
  const std::size_t q = edge_with_nodes(odd, 5);
  EdgeDiscretization& d = odd.boundary.edges[q];
  const std::int64_t dropped = d.node_ids[1];
  for (auto* v : {&d.node_ids}) v->erase(v->begin() + 1);
  d.points.erase(d.points.begin() + 1), d.arc.erase(d.arc.begin() + 1), d.target.erase(d.target.begin() + 1);
  for (auto& n : d.virtual_vertex_nodes) --n;
  for (auto& edge : odd.boundary.edges)
    for (auto& id : edge.node_ids)
      if (id > dropped) --id;
  --odd.boundary.node_count;
  auto p = prepare_surface(quads.surface, quads.sizing, {}, PipelineLimits{}, nullptr, &odd);
  EXPECT_EQ(p.status().code(), absl::StatusCode::kInvalidArgument) << p.status();
  EXPECT_THAT(p.status().message(), HasSubstr("face_job.edges[" + std::to_string(q) + "]"));
}

TEST(FaceJob, MeasureFaceGivesTheStatisticsMeshFaceGaveInAnyOrder) {
  const Case c = box_case();
  SummaryBuilder direct(c.whole->boundary.node_count), remeasured(c.whole->boundary.node_count),
      reversed(c.whole->boundary.node_count);
  std::vector<FaceResult> results;
  for (int g : c.whole->groups_to_mesh) {
    auto group = mesh_group(*c.whole, g);
    ASSERT_TRUE(group.ok()) << group.status();
    ASSERT_EQ(group->size(), 1u);
    FaceResult* meshed = &group->front();
    auto measured = measure_face(*c.whole, meshed->mesh);
    ASSERT_TRUE(measured.ok()) << measured.status();
    EXPECT_EQ(measured->quality.elements, meshed->quality.elements);
    EXPECT_EQ(measured->quality.chamber_elements, meshed->quality.chamber_elements);
    EXPECT_EQ(measured->quality.triangle.min_angle_deg.min, meshed->quality.triangle.min_angle_deg.min);
    EXPECT_EQ(measured->quality.triangle.min_angle_deg.p1, meshed->quality.triangle.min_angle_deg.p1);
    EXPECT_EQ(measured->quality.far_field.conforming, meshed->quality.far_field.conforming);
    EXPECT_EQ(measured->quality.chamber.conforming, meshed->quality.chamber.conforming);
    direct.add(*meshed);
    remeasured.add(*measured);
    results.push_back(std::move(*meshed));
  }
  // Faces finish in any order (threads, replicas): the summary must not care,
  // down to the last bit of its means.
  for (auto it = results.rbegin(); it != results.rend(); ++it) reversed.add(*it);
  const SurfaceSummary a = direct.finish(0), b = remeasured.finish(0), r = reversed.finish(0);
  EXPECT_EQ(a.quality.triangle.min_angle_deg.mean, r.quality.triangle.min_angle_deg.mean);
  EXPECT_EQ(a.quality.triangle.gamma.mean, r.quality.triangle.gamma.mean);
  EXPECT_EQ(a.quality.far_field.mean_ratio, r.quality.far_field.mean_ratio);
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.quality.max_neighbour_size_ratio, b.quality.max_neighbour_size_ratio);
  EXPECT_EQ(a.quality.far_field.edges, b.quality.far_field.edges);
  EXPECT_EQ(a.quality.triangle.min_angle_deg.p1, b.quality.triangle.min_angle_deg.p1);
}

}  // namespace
}  // namespace bicameral
