// The one proto -> core translation: a surface sent as a file's bytes reads
// exactly as the CLI reads the file, bad shapes and bad files are
// InvalidArgument naming the field, and request_from_proto carries every part.
#include "api/convert.h"

#include <set>

#include <gtest/gtest.h>

#include "core/io/file_bytes.h"
#include "core/io/read_surface.h"

namespace bicameral {
namespace {

const std::string kPlate = std::string(BICAMERAL_TEST_DATA) + "/plate.msh";

v1::MeshRequest plate_request_as_file() {
  v1::MeshRequest r;
  auto bytes = read_file_bytes(kPlate);
  EXPECT_TRUE(bytes.ok());
  r.mutable_surface()->mutable_file()->set_data(*bytes);
  r.mutable_surface()->mutable_file()->set_format("MSH");
  r.mutable_sizing()->set_global_size(8);
  r.mutable_sizing()->set_element_type(v1::ELEMENT_TYPE_TRIANGLE);
  return r;
}

TEST(SurfaceFromProto, AFileReadsAsTheCliReadsIt) {
  const auto direct = read_surface_file(kPlate);
  ASSERT_TRUE(direct.ok()) << direct.status();
  const auto sent = surface_from_proto(plate_request_as_file().surface());
  ASSERT_TRUE(sent.ok()) << sent.status();
  ASSERT_EQ(sent->nodes.size(), direct->nodes.size());
  ASSERT_EQ(sent->triangles, direct->triangles);
  EXPECT_EQ(sent->face_ids, direct->face_ids);
  EXPECT_EQ(sent->corner_hints, direct->corner_hints);
  for (std::size_t i = 0; i < sent->nodes.size(); ++i) EXPECT_EQ(sent->nodes[i], direct->nodes[i]);
}

TEST(SurfaceFromProto, AFileWithArraysIsRefusedNamingBoth) {
  v1::Surface s = plate_request_as_file().surface();
  s.add_coordinates(1.0);
  const auto r = surface_from_proto(s);
  ASSERT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message().find("surface.file and surface.coordinates"), std::string::npos) << r.status();
}

TEST(SurfaceFromProto, AFileWithoutFormatIsRefused) {
  v1::Surface s = plate_request_as_file().surface();
  s.mutable_file()->clear_format();
  const auto r = surface_from_proto(s);
  ASSERT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message().find("surface.file.format"), std::string::npos) << r.status();
}

TEST(SurfaceFromProto, UnreadableBytesAreInvalidArgumentWithTheReadersMessage) {
  v1::Surface s;
  s.mutable_file()->set_data("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 2");
  s.mutable_file()->set_format("msh");
  auto r = surface_from_proto(s);
  ASSERT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(r.status().message().rfind("surface.file: MSH line", 0), 0u) << r.status();
  s.mutable_file()->set_format("step");
  r = surface_from_proto(s);
  ASSERT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message().find("unknown surface format 'step'"), std::string::npos) << r.status();
}

TEST(SurfaceFromProto, ArrayShapesAreCheckedNamingTheField) {
  v1::Surface s;
  s.add_coordinates(0), s.add_coordinates(0);
  auto r = surface_from_proto(s);
  ASSERT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message().find("surface.coordinates has 2 values"), std::string::npos) << r.status();
  s.add_coordinates(0);
  s.add_triangles(0);
  r = surface_from_proto(s);
  EXPECT_NE(r.status().message().find("surface.triangles has 1 values"), std::string::npos) << r.status();
}

TEST(RequestFromProto, CarriesSurfaceSizingOptionsAndFaceJob) {
  v1::MeshRequest r = plate_request_as_file();
  r.mutable_sizing()->set_beta(1.3);
  r.mutable_options()->set_statistics_only(true);
  auto* c = r.mutable_sizing()->add_local_controls();
  c->set_kind(v1::SOURCE_KIND_FACE_POINT);
  c->mutable_location()->set_x(50), c->mutable_location()->set_y(50);
  c->set_local_size(0.5), c->set_radius(5);
  auto core = request_from_proto(r);
  ASSERT_TRUE(core.ok()) << core.status();
  EXPECT_GT(core->surface.triangles.size(), 0u);
  EXPECT_EQ(core->sizing.global_size, 8);
  EXPECT_EQ(core->sizing.beta, 1.3);
  ASSERT_EQ(core->sizing.local_controls.size(), 1u);
  EXPECT_EQ(core->sizing.local_controls[0].kind, SourceKind::kFacePoint);
  EXPECT_TRUE(core->options.statistics_only);
  EXPECT_FALSE(core->face_job.has_value());

  r.mutable_face_job()->add_face_ids(1);
  core = request_from_proto(r);
  ASSERT_TRUE(core.ok()) << core.status();
  ASSERT_TRUE(core->face_job.has_value());
  EXPECT_EQ(core->face_job->face_ids, std::vector<int>{1});
}

TEST(RequestFromProto, CarriesTheSmallFeatureTolerance) {
  v1::MeshRequest r = plate_request_as_file();
  r.mutable_sizing()->set_small_feature_tolerance(0.5);
  auto core = request_from_proto(r);
  ASSERT_TRUE(core.ok()) << core.status();
  EXPECT_EQ(core->sizing.small_feature_tolerance, 0.5);
}

TEST(AcceptedToProto, CountsOutputFacesAndFlagsTheCutsOfAClosedFace) {
  auto sphere = read_surface_file(std::string(BICAMERAL_TEST_DATA) + "/cad/sphere.msh");
  ASSERT_TRUE(sphere.ok()) << sphere.status();
  SizingRequest sizing;
  sizing.global_size = 4;
  MeshOptions options;
  options.include_edge_discretization = true;
  auto prepared = prepare_surface(*sphere, sizing, options, PipelineLimits{});
  ASSERT_TRUE(prepared.ok()) << prepared.status();
  v1::Accepted accepted;
  accepted_to_proto(**prepared, "job", &accepted);
  EXPECT_EQ(accepted.face_count(), 1u);  // two pieces, one output face
  EXPECT_EQ(accepted.faces_to_mesh(), 1u);
  ASSERT_GT(accepted.edges_size(), 0);
  for (const auto& edge : accepted.edges()) {
    EXPECT_TRUE(edge.seam());
    ASSERT_EQ(edge.face_ids_size(), 2);
    EXPECT_EQ(edge.face_ids(0), 1);
    EXPECT_EQ(edge.face_ids(1), 1);
  }
}

TEST(RequestFromProto, TheFirstBadPartIsReportedByItsPath) {
  v1::MeshRequest r = plate_request_as_file();
  r.mutable_sizing()->set_element_type(v1::ELEMENT_TYPE_UNSPECIFIED);
  auto core = request_from_proto(r);
  ASSERT_EQ(core.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(core.status().message().find("sizing.element_type"), std::string::npos) << core.status();
  r = plate_request_as_file();
  r.mutable_sizing()->add_local_controls()->set_kind(static_cast<v1::SourceKind>(9));
  core = request_from_proto(r);
  ASSERT_EQ(core.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(core.status().message().find("sizing.local_controls[0].kind"), std::string::npos) << core.status();
}

}  // namespace
}  // namespace bicameral

namespace bicameral {
namespace {

// What a thin client reads back from a discretize_only call: the surface as
// the server read it (each triangle tagged with its topology face), the
// element estimate, and one digest per face.
TEST(AcceptedToProto, CarriesTheSurfaceAsReadTheEstimateAndTheFaceDigests) {
  const std::string box = std::string(BICAMERAL_TEST_DATA) + "/box.stl";  // faces found by feature angle
  v1::MeshRequest r;
  auto bytes = read_file_bytes(box);
  ASSERT_TRUE(bytes.ok());
  r.mutable_surface()->mutable_file()->set_data(*bytes);
  r.mutable_surface()->mutable_file()->set_format("stl");
  r.mutable_sizing()->set_global_size(4);
  r.mutable_sizing()->set_element_type(v1::ELEMENT_TYPE_TRIANGLE);
  r.mutable_options()->set_discretize_only(true);
  r.mutable_options()->set_include_surface(true);
  r.mutable_options()->set_include_edge_discretization(true);
  auto core = request_from_proto(r);
  ASSERT_TRUE(core.ok()) << core.status();
  const std::size_t triangles = core->surface.triangles.size();
  auto prepared = prepare_surface(std::move(core->surface), core->sizing, core->options, PipelineLimits{});
  ASSERT_TRUE(prepared.ok()) << prepared.status();
  v1::Accepted a;
  accepted_to_proto(**prepared, "job", &a);
  EXPECT_EQ(a.face_count(), 6u);
  EXPECT_EQ(a.faces_to_mesh(), 0u);
  EXPECT_GT(a.estimated_elements(), 1000u);  // 2 (60·40 + 60·20 + 40·20) / (√3/4 · 16) ≈ 1270
  EXPECT_EQ(static_cast<std::size_t>(a.surface().triangles_size()), 3 * triangles);
  ASSERT_EQ(static_cast<std::size_t>(a.surface().face_ids_size()), triangles);
  std::set<int> ids(a.surface().face_ids().begin(), a.surface().face_ids().end());
  EXPECT_EQ(ids.size(), 6u);
  ASSERT_EQ(a.face_fingerprints_size(), 6);
  std::set<std::uint64_t> digests;
  for (const auto& fp : a.face_fingerprints()) {
    EXPECT_TRUE(ids.count(fp.face_id())) << fp.face_id();
    digests.insert(fp.digest());
  }
  EXPECT_EQ(digests.size(), 6u);  // every face differs (its own edges)

  // Without the options: no surface, no digests, still the estimate.
  r.mutable_options()->clear_include_surface();
  r.mutable_options()->clear_include_edge_discretization();
  core = request_from_proto(r);
  ASSERT_TRUE(core.ok());
  prepared = prepare_surface(std::move(core->surface), core->sizing, core->options, PipelineLimits{});
  ASSERT_TRUE(prepared.ok());
  v1::Accepted b;
  accepted_to_proto(**prepared, "job", &b);
  EXPECT_FALSE(b.has_surface());
  EXPECT_EQ(b.face_fingerprints_size(), 0);
  EXPECT_EQ(b.estimated_elements(), a.estimated_elements());
}

}  // namespace
}  // namespace bicameral
