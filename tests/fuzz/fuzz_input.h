// File: fuzz_input.h
// Turns fuzzer bytes into core inputs: a small surface (nodes from pairs of
// bytes on a coarse lattice, so coincident and collinear cases are common)
// and a sizing request.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

#include "absl/strings/match.h"
#include "core/mesh/sizing_request.h"
#include "core/mesh/surface.h"
#include "core/pipeline/mesh_group.h"

namespace bicameral::fuzz {

class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool empty() const { return pos_ >= size_; }
  std::uint8_t next() { return pos_ < size_ ? data_[pos_++] : 0; }
  // A coordinate with a few special values (NaN, inf, huge) mixed in.
  double coordinate() {
    const std::uint8_t b = next();
    if (b == 255) return std::numeric_limits<double>::quiet_NaN();
    if (b == 254) return std::numeric_limits<double>::infinity();
    if (b == 253) return 1e300;
    return static_cast<double>(b % 32) * 2.0 + static_cast<double>(next() % 4) * 0.25;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_, pos_ = 0;
};

// A face job's result with an inverted element: mesh_face reports one as an
// Internal status (core/pipeline/face_checks.h), an answer should carry none.
inline bool inverted(const absl::StatusOr<FaceResult>& face) {
  if (face.ok()) return face->quality.inverted != 0;
  return absl::IsInternal(face.status()) && absl::StrContains(face.status().message(), " are inverted");
}

// The same for a face group's output faces (mesh_group).
inline bool inverted(const absl::StatusOr<std::vector<FaceResult>>& faces) {
  if (!faces.ok()) return absl::IsInternal(faces.status()) && absl::StrContains(faces.status().message(), " are inverted");
  for (const FaceResult& face : *faces)
    if (face.quality.inverted != 0) return true;
  return false;
}

inline Surface surface_from(Bytes& in, bool planar) {
  Surface s;
  const int nodes = 3 + in.next() % 24, triangles = 1 + in.next() % 32;
  for (int i = 0; i < nodes; ++i) {
    const double x = in.coordinate(), y = in.coordinate();
    s.nodes.emplace_back(x, y, planar ? 0.0 : in.coordinate());
  }
  for (int t = 0; t < triangles; ++t)
    s.triangles.push_back({in.next() % (nodes + 1), in.next() % (nodes + 1), in.next() % (nodes + 1)});
  if (in.next() % 2)
    for (int t = 0; t < triangles; ++t) s.face_ids.push_back(1 + in.next() % 3);
  return s;
}

inline SizingRequest sizing_from(Bytes& in) {
  SizingRequest r;
  r.global_size = 0.5 + in.next() % 16;
  r.beta = 1.1 + 0.1 * (in.next() % 10);
  const int controls = in.next() % 3;
  for (int c = 0; c < controls; ++c) {
    LocalControl lc;
    lc.kind = static_cast<SourceKind>(in.next() % 3);
    lc.location = Vec3(in.coordinate(), in.coordinate(), 0.0);
    lc.local_size = 0.25 + 0.25 * (in.next() % 16);
    lc.radius = 0.5 * (in.next() % 20);  // 0 is invalid: the validator must say so
    r.local_controls.push_back(lc);
  }
  return r;
}

}  // namespace bicameral::fuzz
