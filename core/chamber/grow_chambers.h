// File: grow_chambers.h
// The advance of all local chambers of one face, together, one layer at a
// time (the paper's Fig. 11–12). In layer k every chamber proposes its
// template's layer-k triangles; a proposal is kept only if it lies in the
// chamber's zone (centroid within R, or within the square of half-side R),
// uses no forbidden node, touches the chamber kept so far along an edge (or
// is a first-layer triangle at the source), and stays clear of the face
// boundary, of every other chamber's kept triangles and of every other
// chamber's layer-k proposals. Where two chambers' proposals would meet,
// both are dropped: the advance stops there for both. A chamber whose layer
// keeps nothing is finished. "Clear" means no crossing or overlap (exact
// predicates) and a gap of at least clearance_factor × the larger local
// size, so the residual mesher gets room for fair triangles.
// Afterwards the clusters are tidied (cluster_state.h) so that each one is
// bounded by simple loops.
#pragma once

#include <functional>
#include <vector>

#include "absl/status/statusor.h"
#include "core/chamber/local_chamber.h"
#include "core/mesh/cancel.h"
#include "core/mesh/planar_domain.h"

namespace bicameral {

struct GrowOptions {
  double clearance_factor = 0.6;
  // Where zones overlap the finer law wins (combined_size.h): the finest
  // size the other controls ask at a chart point, in the chambers' units
  // (chart lengths, a quad face's triangles), for the chamber of `control`;
  // +inf where none asks under s_g. Empty: no other control is looked at.
  std::function<double(int control, const Vec2& point)> finer_size;
  // A triangle is kept only where finer_size is at least this share of its
  // size: coarser, the residual beside it could not grade down to the law.
  double finer_share = 0.8;
};

// @param[in] domain     the face's loops in its chart (outer CCW, holes CW)
// @param[in] chambers   the face's chambers, templates[i] built for chambers[i]
// @param[in] templates  from build_chamber_template
// @param[in] cancel     optional, polled once per layer
// @return every kept chamber triangle over the face's points and the new
//         chamber nodes; the cancel token's status when stopped.
absl::StatusOr<ChamberMesh> grow_chambers(const PlanarDomain& domain, const std::vector<LocalChamber>& chambers,
                                          const std::vector<ChamberTemplate>& templates, const GrowOptions& options,
                                          const CancelToken* cancel = nullptr);

}  // namespace bicameral
