// File: request_limits.h
// Count and size limits on every repeated field (and string) of a
// MeshRequest, checked before any of it is converted: a request over one is
// refused for the cost of counting, not of the work it asks for (100,000
// layer radii once took 7 s and 300 MB to be refused). Each error names the
// field and the limit. The limits are core's own (SurfaceLimits,
// SizingLimits) or follow from them.
#pragma once

#include <cstddef>
#include <cstdint>

#include "absl/status/status.h"
#include "bicameral/v1/mesher.pb.h"
#include "core/validate/validate_sizing.h"
#include "core/validate/validate_surface.h"

namespace bicameral {

struct RequestLimits {
  SurfaceLimits surface;  // triangles and nodes: RESOURCE_EXHAUSTED (a server setting)
  SizingLimits sizing;    // controls and layers: INVALID_ARGUMENT (the API's caps)
  // A face job's edges, node ids over all edges: every boundary segment is a
  // side of an output element, so 3 per element of the output limit.
  std::uint64_t max_boundary_nodes = 150'000'000;
  std::size_t max_request_id_bytes = 256;  // it goes into every log line
  std::size_t max_format_bytes = 16;       // surface.file.format
};

// @return OK, InvalidArgument (an API cap) or ResourceExhausted (a server
//         limit), naming the field, its count and the limit.
absl::Status check_request_limits(const v1::MeshRequest& in, const RequestLimits& limits);

}  // namespace bicameral
