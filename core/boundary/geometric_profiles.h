// File: geometric_profiles.h
// The geometric sizes (core/sizing/geometric_sizes.h) on the boundary: each
// edge's size profile becomes the finer of the controls' law and the
// geometric size along the edge (linear between its input nodes), so the
// discretization follows curved edges, fillets, narrow faces and the sides
// of sharp corners, and the faces' residual fields grade away from that
// spacing.
#pragma once

#include <vector>

#include "core/boundary/boundary_discretization.h"
#include "core/mesh/surface.h"
#include "core/sizing/geometric_sizes.h"
#include "core/topology/topology.h"

namespace bicameral {

// @param[in]     sizes     the geometric sizes: at each input node, and the
//                           sharp corners, whose two sides take
//                           SharpCorner::size_at of the arc from the tip
//                           (in place of the node sizes within tip_size)
// @param[in]     cap        s_g: edges whose nodes are all at it and that
//                           end at no sharp corner keep their profile
// @param[in,out] profiles   one per topology edge
void add_geometric_sizes(const Surface& surface, const Topology& topology, const GeometricSizes& sizes, double cap,
                         std::vector<EdgeSizeProfile>& profiles);

}  // namespace bicameral
