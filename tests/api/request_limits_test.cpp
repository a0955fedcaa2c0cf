// Every repeated field of a MeshRequest has a count limit, checked before
// anything is converted; the error names the field and the limit. A
// negative topology_ref is refused, not taken as "not given".
#include "api/request_limits.h"

#include <gtest/gtest.h>

#include "api/convert.h"

namespace bicameral {
namespace {

v1::MeshRequest square() {
  v1::MeshRequest r;
  for (double c : {0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 0.0}) r.mutable_surface()->add_coordinates(c);
  for (unsigned v : {0u, 1u, 2u, 0u, 2u, 3u}) r.mutable_surface()->add_triangles(v);
  r.mutable_sizing()->set_global_size(0.25);
  r.mutable_sizing()->set_element_type(v1::ELEMENT_TYPE_TRIANGLE);
  return r;
}

void expect_over(const v1::MeshRequest& r, const RequestLimits& limits, absl::StatusCode code,
                 const std::string& field, const std::string& limit) {
  const absl::Status st = request_from_proto(r, limits).status();
  EXPECT_EQ(st.code(), code) << st;
  EXPECT_NE(st.message().find(field), std::string::npos) << st;
  EXPECT_NE(st.message().find("over the limit of " + limit), std::string::npos) << st;
}

TEST(RequestLimits, EveryRepeatedFieldIsCountedFirstAndNamedWithItsLimit) {
  RequestLimits small;
  small.surface.max_nodes = 3;
  small.surface.max_triangles = 1;
  small.sizing.max_controls = 1;
  small.sizing.max_layers = 2;
  small.max_boundary_nodes = 2;
  const auto resource = absl::StatusCode::kResourceExhausted, invalid = absl::StatusCode::kInvalidArgument;
  v1::MeshRequest r = square();
  expect_over(r, small, resource, "surface.coordinates", "3");
  small.surface.max_nodes = 4;
  expect_over(r, small, resource, "surface.triangles", "1");
  small.surface.max_triangles = 2;
  for (int i = 0; i < 3; ++i) r.mutable_surface()->add_face_ids(1);
  expect_over(r, small, resource, "surface.face_ids", "2");
  r = square();
  for (int i = 0; i < 5; ++i) r.mutable_surface()->add_corner_nodes(0);
  expect_over(r, small, resource, "surface.corner_nodes", "4");
  r = square();
  r.mutable_sizing()->add_local_controls();
  r.mutable_sizing()->add_local_controls();
  expect_over(r, small, invalid, "sizing.local_controls", "1");
  r = square();
  auto* layers = r.mutable_sizing()->add_local_controls()->mutable_layers();
  for (double radius : {1.0, 2.0, 3.0}) layers->add_layer_radii(radius);
  expect_over(r, small, invalid, "sizing.local_controls[0].layers.layer_radii", "2");
  layers->clear_layer_radii();
  layers->set_count(3);
  expect_over(r, small, invalid, "sizing.local_controls[0].layers.count", "2");
  r = square();
  r.set_request_id(std::string(300, 'x'));
  expect_over(r, small, invalid, "request_id", "256");
  r = square();
  for (int i = 0; i < 3; ++i) r.mutable_face_job()->add_face_ids(1);
  expect_over(r, small, resource, "face_job.face_ids", "2");
  r = square();
  for (int i = 0; i < 7; ++i) r.mutable_face_job()->add_edges();
  expect_over(r, small, resource, "face_job.edges", "6");
  r = square();
  for (int i = 0; i < 3; ++i) r.mutable_face_job()->add_edges()->add_node_ids(i);
  expect_over(r, small, resource, "face_job.edges[*].node_ids", "2");
  r = square();
  r.mutable_face_job()->add_edges()->add_virtual_vertex_nodes(0);
  expect_over(r, small, invalid, "face_job.edges[0].virtual_vertex_nodes", "0");
}

// The probe of issue 25: 100,000 explicit radii, refused by their count.
TEST(RequestLimits, HundredThousandLayerRadiiAreRefusedBeforeAnyIsRead) {
  v1::MeshRequest r = square();
  v1::LocalControl* c = r.mutable_sizing()->add_local_controls();
  c->mutable_layers()->set_function(v1::LAYER_FUNCTION_EXPLICIT);
  for (int i = 1; i <= 100000; ++i) c->mutable_layers()->add_layer_radii(i);
  const absl::Status st = check_request_limits(r, RequestLimits{});
  EXPECT_EQ(st.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(st.message(),
            "sizing.local_controls[0].layers.layer_radii has 100000 entries, over the limit of 1000");
}

TEST(RequestLimits, ANegativeTopologyRefIsRefusedNamingTheField) {
  v1::MeshRequest r = square();
  v1::LocalControl* c = r.mutable_sizing()->add_local_controls();
  c->set_kind(v1::SOURCE_KIND_FACE_POINT);
  c->set_local_size(0.1);
  c->set_radius(0.2);
  c->set_topology_ref(-3);
  auto core = request_from_proto(r);
  ASSERT_TRUE(core.ok()) << core.status();  // a shape check passes; the value is core's to judge
  const absl::Status st = validate_sizing(core->sizing);
  EXPECT_EQ(st.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(st.message().find("sizing.local_controls[0].topology_ref must be >= 0"), std::string::npos) << st;
}

}  // namespace
}  // namespace bicameral
