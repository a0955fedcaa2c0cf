// Chunked streaming: every chunk under the budget, filled straight from the
// core mesh, and the chunks assembled back to exactly the meshed face; a
// stream out of order or out of shape is DataLoss.
#include "api/chunk_face.h"

#include <gtest/gtest.h>

#include <vector>

#include "api/convert.h"

namespace bicameral {
namespace {

FaceResult big_face(int nodes, int elements, ElementType type = ElementType::kTriangle) {
  FaceResult f;
  f.mesh.face_id = 7;
  f.mesh.element_type = type;
  for (int i = 0; i < nodes; ++i) {
    f.mesh.node_ids.push_back((std::int64_t{8} << 36) + i);
    f.mesh.nodes.emplace_back(i * 0.5, -i * 0.25, 3.0 + 1e-9 * i);
  }
  const int k = f.mesh.nodes_per_element();
  for (int e = 0; e < elements; ++e) {
    for (int c = 0; c < k; ++c) f.mesh.elements.push_back((e + c) % nodes);
    f.mesh.zones.push_back(e % 3 == 0 ? Zone::kChamber : Zone::kResidual);
  }
  f.quality.triangle.min_angle_deg.min = 42.5;
  f.curved = true;
  f.fidelity.max_node_distance = 0.125;
  f.seconds = 1.25;
  return f;
}

std::vector<v1::FaceMesh> events_of(const FaceChunks& chunks) {
  std::vector<v1::FaceMesh> out(chunks.size());
  for (int k = 0; k < chunks.size(); ++k) chunks.fill(k, &out[k]);
  return out;
}

void expect_same_mesh(const FaceMesh& got, const FaceMesh& want) {
  EXPECT_EQ(got.face_id, want.face_id);
  EXPECT_EQ(got.element_type, want.element_type);
  EXPECT_EQ(got.node_ids, want.node_ids);
  ASSERT_EQ(got.nodes.size(), want.nodes.size());
  for (std::size_t i = 0; i < got.nodes.size(); ++i) EXPECT_EQ(got.nodes[i], want.nodes[i]) << "node " << i;
  EXPECT_EQ(got.elements, want.elements);
  EXPECT_EQ(got.zones, want.zones);
}

TEST(ChunkFace, SmallFaceIsOneEventTheSameAsTheWholeFace) {
  const FaceResult face = big_face(10, 12);
  const FaceChunks chunks(face, /*statistics_only=*/false, 1 << 20);
  ASSERT_EQ(chunks.size(), 1);
  v1::FaceMesh event, whole;
  chunks.fill(0, &event);
  face_to_proto(face, false, &whole);
  EXPECT_EQ(event.chunks(), 0u);
  EXPECT_EQ(event.SerializeAsString(), whole.SerializeAsString());
  FaceAssembler assembler;
  const absl::StatusOr<bool> done = assembler.add(event);
  ASSERT_TRUE(done.ok()) << done.status();
  EXPECT_TRUE(*done);
  expect_same_mesh(assembler.mesh(), face.mesh);
  EXPECT_EQ(assembler.stats().quality().min_angle(), 42.5);
  EXPECT_EQ(assembler.stats().node_ids_size(), 0);
}

TEST(ChunkFace, StatisticsOnlyIsOneEventWithoutArrays) {
  const FaceResult face = big_face(60000, 120000);
  const FaceChunks chunks(face, /*statistics_only=*/true, 64 << 10);
  ASSERT_EQ(chunks.size(), 1);
  v1::FaceMesh event;
  chunks.fill(0, &event);
  EXPECT_EQ(event.node_ids_size(), 0);
  EXPECT_EQ(event.elements_size(), 0);
  EXPECT_EQ(event.quality().min_angle(), 42.5);
}

TEST(ChunkFace, LargeFacesAreSplitUnderTheBudgetAndAssembleExactly) {
  for (ElementType type : {ElementType::kTriangle, ElementType::kQuad}) {
    const FaceResult face = big_face(60000, 120000, type);
    const std::size_t budget = 64 << 10;
    v1::FaceMesh whole;
    face_to_proto(face, false, &whole);
    ASSERT_GT(whole.ByteSizeLong(), 20 * budget);
    const std::vector<v1::FaceMesh> events = events_of(FaceChunks(face, false, budget));
    ASSERT_GT(events.size(), 20u);
    FaceAssembler assembler;
    for (std::size_t k = 0; k < events.size(); ++k) {
      EXPECT_LE(events[k].ByteSizeLong(), budget) << "chunk " << k;
      EXPECT_EQ(events[k].chunk(), k);
      EXPECT_EQ(events[k].chunks(), events.size());
      EXPECT_EQ(events[k].has_quality(), k + 1 == events.size());
      EXPECT_EQ(events[k].has_fidelity(), k + 1 == events.size());
      const absl::StatusOr<bool> done = assembler.add(events[k]);
      ASSERT_TRUE(done.ok()) << done.status();
      EXPECT_EQ(*done, k + 1 == events.size());
    }
    expect_same_mesh(assembler.mesh(), face.mesh);
    EXPECT_EQ(assembler.stats().quality().min_angle(), 42.5);
    EXPECT_EQ(assembler.stats().mesh_seconds(), 1.25);
    // The wire is the whole face cut in ranges: a client that concatenates
    // the arrays (the Python package, the page) gets the whole face's.
    v1::FaceMesh joined;
    for (const v1::FaceMesh& e : events) {
      joined.mutable_node_ids()->MergeFrom(e.node_ids());
      joined.mutable_coordinates()->MergeFrom(e.coordinates());
      joined.mutable_elements()->MergeFrom(e.elements());
      joined.mutable_zones()->MergeFrom(e.zones());
    }
    EXPECT_EQ(joined.node_ids_size(), whole.node_ids_size());
    EXPECT_TRUE(std::equal(joined.coordinates().begin(), joined.coordinates().end(), whole.coordinates().begin()));
    EXPECT_TRUE(std::equal(joined.elements().begin(), joined.elements().end(), whole.elements().begin()));
    EXPECT_TRUE(std::equal(joined.zones().begin(), joined.zones().end(), whole.zones().begin()));
  }
}

TEST(ChunkFace, OneAssemblerTakesFaceAfterFace) {
  const FaceResult a = big_face(6000, 12000), b = big_face(50, 80, ElementType::kQuad);
  FaceAssembler assembler;
  for (const FaceResult* face : {&a, &b, &a}) {
    const std::vector<v1::FaceMesh> events = events_of(FaceChunks(*face, false, 16 << 10));
    for (std::size_t k = 0; k < events.size(); ++k) {
      const absl::StatusOr<bool> done = assembler.add(events[k]);
      ASSERT_TRUE(done.ok()) << done.status();
      EXPECT_EQ(*done, k + 1 == events.size());
    }
    expect_same_mesh(assembler.mesh(), face->mesh);
  }
}

TEST(ChunkFace, AStreamOutOfOrderOrOutOfShapeIsDataLoss) {
  const std::vector<v1::FaceMesh> events = events_of(FaceChunks(big_face(6000, 12000), false, 16 << 10));
  ASSERT_GT(events.size(), 3u);
  const auto fails = [](std::vector<v1::FaceMesh> stream) {
    FaceAssembler assembler;
    for (const v1::FaceMesh& e : stream) {
      const absl::StatusOr<bool> done = assembler.add(e);
      if (!done.ok()) return done.status();
    }
    return absl::OkStatus();
  };
  EXPECT_TRUE(fails(events).ok());
  {  // a chunk skipped
    std::vector<v1::FaceMesh> s = events;
    s.erase(s.begin() + 1);
    const absl::Status st = fails(s);
    EXPECT_EQ(st.code(), absl::StatusCode::kDataLoss);
    EXPECT_NE(st.message().find("chunk 2 of"), std::string::npos) << st;
  }
  {  // another face starting before this one ended
    std::vector<v1::FaceMesh> s(events.begin(), events.begin() + 2);
    s.push_back(events[0]);
    EXPECT_EQ(fails(s).code(), absl::StatusCode::kDataLoss);
  }
  {  // an element naming a node the face does not have
    std::vector<v1::FaceMesh> s = events;
    s.back().set_elements(0, 6000);
    const absl::Status st = fails(s);
    EXPECT_EQ(st.code(), absl::StatusCode::kDataLoss);
    EXPECT_NE(st.message().find("element node 6000 out of range"), std::string::npos) << st;
  }
  {  // coordinates not in triples of the node ids
    std::vector<v1::FaceMesh> s = events;
    s[1].add_coordinates(1.0);
    EXPECT_EQ(fails(s).code(), absl::StatusCode::kDataLoss);
  }
  {  // zones on some elements only
    std::vector<v1::FaceMesh> s = events;
    s[0].clear_zones();
    EXPECT_EQ(fails(s).code(), absl::StatusCode::kDataLoss);
  }
}

}  // namespace
}  // namespace bicameral
