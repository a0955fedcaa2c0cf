// File: chunk_face.cc
#include "api/chunk_face.h"

#include <algorithm>

#include "absl/strings/str_format.h"
#include "api/convert.h"

namespace bicameral {
namespace {

// Upper bounds of the encoded size of one node (id varint + 3 doubles) and
// one element (4 index varints + a zone), tags and packing included.
constexpr std::size_t kNodeBytes = 10 + 3 * 8 + 2;
constexpr std::size_t kElementBytes = 4 * 5 + 2 + 2;

v1::ElementType element_type_to_proto(ElementType type) {
  return type == ElementType::kQuad ? v1::ELEMENT_TYPE_QUAD : v1::ELEMENT_TYPE_TRIANGLE;
}

absl::Status data_loss(const v1::FaceMesh& event, absl::string_view what) {
  return absl::DataLossError(absl::StrFormat("face %d: %s in the streamed mesh", event.face_id(), what));
}

}  // namespace

FaceChunks::FaceChunks(const FaceResult& face, bool statistics_only, std::size_t chunk_bytes) : face_(face) {
  chunk_bytes = std::max<std::size_t>(chunk_bytes, 4096);
  const FaceMesh& m = face.mesh;
  // Every node's three doubles alone take 24 bytes: past that bound the
  // face is chunked without building it whole first.
  if (statistics_only || 24 * m.nodes.size() + m.elements.size() <= chunk_bytes) {
    whole_.emplace();
    face_to_proto(face, statistics_only, &*whole_);
    if (whole_->ByteSizeLong() <= chunk_bytes) return;
    whole_.reset();
  }
  const int nodes = static_cast<int>(m.nodes.size()), elements = static_cast<int>(m.element_count());
  nodes_per_chunk_ = static_cast<int>(std::max<std::size_t>(1, chunk_bytes / 2 / kNodeBytes));
  elements_per_chunk_ = static_cast<int>(std::max<std::size_t>(1, chunk_bytes / 2 / kElementBytes));
  chunks_ = std::max((nodes + nodes_per_chunk_ - 1) / nodes_per_chunk_,
                     (elements + elements_per_chunk_ - 1) / elements_per_chunk_);
}

void FaceChunks::fill(int k, v1::FaceMesh* out) const {
  if (whole_) {
    *out = *whole_;
    return;
  }
  const FaceMesh& m = face_.mesh;
  const int per_element = m.nodes_per_element();
  const int nodes = static_cast<int>(m.nodes.size()), elements = static_cast<int>(m.element_count());
  out->set_face_id(m.face_id);
  out->set_element_type(element_type_to_proto(m.element_type));
  out->set_chunk(static_cast<std::uint32_t>(k));
  out->set_chunks(static_cast<std::uint32_t>(chunks_));
  const int n0 = std::min(nodes, k * nodes_per_chunk_), n1 = std::min(nodes, (k + 1) * nodes_per_chunk_);
  const int e0 = std::min(elements, k * elements_per_chunk_), e1 = std::min(elements, (k + 1) * elements_per_chunk_);
  auto* ids = out->mutable_node_ids();
  ids->Reserve(n1 - n0);
  for (int i = n0; i < n1; ++i) ids->AddAlreadyReserved(static_cast<std::uint64_t>(m.node_ids[i]));
  auto* xyz = out->mutable_coordinates();
  xyz->Reserve(3 * (n1 - n0));
  for (int i = n0; i < n1; ++i)
    for (int c = 0; c < 3; ++c) xyz->AddAlreadyReserved(m.nodes[i][c]);
  auto* nodes_of = out->mutable_elements();
  nodes_of->Reserve(per_element * (e1 - e0));
  for (int i = per_element * e0; i < per_element * e1; ++i)
    nodes_of->AddAlreadyReserved(static_cast<std::uint32_t>(m.elements[i]));
  if (!m.zones.empty()) {
    auto* zones = out->mutable_zones();
    zones->Reserve(e1 - e0);
    for (int i = e0; i < e1; ++i) zones->AddAlreadyReserved(static_cast<std::uint32_t>(m.zones[i]));
  }
  if (k + 1 == chunks_) {
    quality_to_proto(face_.quality, out->mutable_quality());
    if (face_.curved) fidelity_to_proto(face_.fidelity, out->mutable_fidelity());
    out->set_mesh_seconds(face_.seconds);
  }
}

absl::StatusOr<bool> FaceAssembler::add(const v1::FaceMesh& event) {
  const bool chunked = event.chunks() > 1;
  if (!chunked || event.chunk() == 0) {
    if (next_chunk_ != 0) return data_loss(event, "a new face before the last one's chunks ended");
    mesh_ = FaceMesh{};
    mesh_.face_id = event.face_id();
    mesh_.element_type = event.element_type() == v1::ELEMENT_TYPE_QUAD ? ElementType::kQuad : ElementType::kTriangle;
    max_index_ = 0;
    // Every chunk but the last is as full as the first: the whole face's
    // room at once (reserved pages the face does not fill are never touched),
    // up to 4096 chunks (4 GiB at the server's default) whatever a stream says.
    const std::size_t events = chunked ? std::min<std::uint32_t>(event.chunks(), 4096) : 1;
    mesh_.node_ids.reserve(events * event.node_ids_size());
    mesh_.nodes.reserve(events * event.node_ids_size());
    mesh_.elements.reserve(events * event.elements_size());
    mesh_.zones.reserve(events * event.zones_size());
  } else if (event.chunk() != next_chunk_ || event.face_id() != mesh_.face_id ||
             event.element_type() != element_type_to_proto(mesh_.element_type)) {
    return data_loss(event, absl::StrFormat("chunk %u of %u out of order (chunk %u of face %d was due)",
                                            event.chunk(), event.chunks(), next_chunk_, mesh_.face_id));
  }
  if (chunked && event.chunk() >= event.chunks()) return data_loss(event, "a chunk past the last");
  if (absl::Status s = append(event); !s.ok()) return s;
  if (chunked && event.chunk() + 1 < event.chunks()) {
    next_chunk_ = event.chunk() + 1;
    return false;
  }
  next_chunk_ = 0;
  if (absl::Status s = finish(event); !s.ok()) return s;
  return true;
}

absl::Status FaceAssembler::append(const v1::FaceMesh& event) {
  const int k = mesh_.nodes_per_element();
  if (event.coordinates_size() != 3 * event.node_ids_size() || event.elements_size() % k != 0 ||
      (event.zones_size() != 0 && event.zones_size() * k != event.elements_size()))
    return data_loss(event, "inconsistent array sizes");
  mesh_.node_ids.insert(mesh_.node_ids.end(), event.node_ids().begin(), event.node_ids().end());
  const auto& xyz = event.coordinates();
  for (int i = 0; i < xyz.size(); i += 3) mesh_.nodes.emplace_back(xyz[i], xyz[i + 1], xyz[i + 2]);
  for (std::uint32_t v : event.elements()) max_index_ = std::max(max_index_, v);
  mesh_.elements.insert(mesh_.elements.end(), event.elements().begin(), event.elements().end());
  for (std::uint32_t z : event.zones()) mesh_.zones.push_back(z == 1 ? Zone::kChamber : Zone::kResidual);
  return absl::OkStatus();
}

absl::Status FaceAssembler::finish(const v1::FaceMesh& last) {
  if (!mesh_.elements.empty() && max_index_ >= mesh_.nodes.size())
    return data_loss(last, absl::StrFormat("element node %u out of range", max_index_));
  if (mesh_.zones.empty()) {
    mesh_.zones.assign(mesh_.element_count(), Zone::kResidual);
  } else if (mesh_.zones.size() != mesh_.element_count()) {
    return data_loss(last, "inconsistent array sizes");
  }
  stats_.Clear();
  stats_.set_face_id(mesh_.face_id);
  stats_.set_element_type(last.element_type());
  stats_.set_mesh_seconds(last.mesh_seconds());
  *stats_.mutable_quality() = last.quality();
  return absl::OkStatus();
}

}  // namespace bicameral
