// File: mesh_face.cpp
// One face: chart → node loops in 2D → local chambers (when the face has
// any) → front mesher on the residual → back to 3D → quality.
#include "core/geom/polygon_area.h"
#include "core/pipeline/mesh_face.h"
#include "core/pipeline/face_checks.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "absl/strings/str_format.h"
#include "core/boundary/loop_segments.h"
#include "core/chamber/chamber_chart.h"
#include "core/chamber/chamber_size_field.h"
#include "core/chamber/chamber_template.h"
#include "core/chamber/face_chambers.h"
#include "core/chamber/grow_chambers.h"
#include "core/chamber/relax_chambers.h"
#include "core/chamber/residual_domains.h"
#include "core/flatten/face_chart.h"
#include "core/front/mesh_planar_domain.h"
#include "core/geom/predicates.h"
#include "core/mesh/status_macros.h"
#include "core/quality/measure_quality.h"
#include "core/residual/residual_size_field.h"
#include "core/residual/split_into_quads.h"

namespace bicameral {
namespace {

// Between stages: each is bounded or polls inside, the gaps between them too.
absl::Status poll(const CancelToken* cancel) { return cancel ? cancel->check() : absl::OkStatus(); }

// The boundary nodes of a face, loop by loop, as the front mesher takes them.
struct FaceLoops {
  PlanarDomain domain;
  std::vector<std::int64_t> node_ids;  // global id of each loop node
  std::vector<Vec3> points3;           // exact 3D position of each loop node
  std::size_t boundary_nodes = 0;      // loop nodes; embedded nodes follow them in domain.points
  std::vector<Vec3> embedded;          // exact 3D position of each embedded (source) node
  std::vector<int> embedded_source;    // its index in VirtualGeometry::sources
};


// The face's loops in its chart, outer loop first and counter-clockwise,
// plus each face-interior source as an embedded node (no loop uses it).
absl::StatusOr<FaceLoops> face_loops(const PreparedSurface& prepared, int face_index, const FaceChart& chart,
                                     const std::vector<std::vector<LoopNode>>& loops) {
  const TopoFace& face = prepared.topology.faces[face_index];
  FaceLoops out;
  std::vector<double> areas;
  for (const auto& loop : loops) {
    std::vector<int> indices;
    for (const LoopNode& node : loop) {
      indices.push_back(static_cast<int>(out.node_ids.size()));
      out.node_ids.push_back(node.id);
      out.points3.push_back(node.point);
      out.domain.points.push_back(chart.to_2d(node.point));
    }
    if (indices.size() < 3)
      return absl::InternalError(absl::StrFormat("face %d: a boundary loop has %d nodes", face.id, indices.size()));
    areas.push_back(loop_signed_area(out.domain.points, indices));
    out.domain.loops.push_back(std::move(indices));
  }
  // The outer loop encloses the largest area and runs counter-clockwise.
  std::size_t outer = 0;
  for (std::size_t i = 1; i < areas.size(); ++i)
    if (std::abs(areas[i]) > std::abs(areas[outer])) outer = i;
  std::swap(out.domain.loops[0], out.domain.loops[outer]);
  std::swap(areas[0], areas[outer]);
  for (std::size_t i = 0; i < areas.size(); ++i)
    if ((i == 0) != (areas[i] > 0))
      return absl::FailedPreconditionError(absl::StrFormat(
          "face %d: loop %d is oriented against the face (%s loop with signed area %g)", face.id, i,
          i == 0 ? "outer" : "inner", areas[i]));
  out.boundary_nodes = out.node_ids.size();
  const auto& sources = prepared.virtual_geometry.sources;
  for (std::size_t k = 0; k < sources.size(); ++k)
    if (sources[k].kind == SourceKind::kFacePoint && sources[k].face == face_index) {
      out.embedded.push_back(sources[k].position);
      out.embedded_source.push_back(static_cast<int>(k));
      out.domain.points.push_back(chart.to_2d(sources[k].position));
    }
  return out;
}

// The bicameral size field seen in a face's chart: the 3D size at the
// surface point, divided by the chart's stretch there.
class ChartSizeField2 final : public SizeField2 {
 public:
  ChartSizeField2(const SourceSizeField& field, const FaceChart& chart) : field_(field), chart_(chart) {}
  double size_at(const Vec2& q) const override { return field_.size_at(chart_.to_3d(q)) / chart_.stretch_at(q); }

 private:
  const SourceSizeField& field_;
  const FaceChart& chart_;
};

// ---- Residual size field (core/residual/residual_size_field.h) -----------
// What each residual domain is meshed with: the spacing realized on its loops
// (boundary segments, chamber fronts) grown by the H-shock bound along
// geodesic paths inside the domain, never coarser than the analytic field.
class ResidualFieldMaker {
 public:
  // spacing_factor: what a loop spacing is in the mesher's units (quad
  // faces mesh coarse loops of 2 h with triangles of kQuadInteriorFactor h).
  ResidualFieldMaker(const SizeField2& analytic, double cap, double beta, double spacing_factor,
                     const CancelToken* cancel)
      : analytic_(analytic), cap_(cap), beta_(beta), spacing_factor_(spacing_factor), cancel_(cancel) {}

  absl::StatusOr<ResidualSizeField> make(const PlanarDomain& d) const {
    std::vector<double> sum(d.points.size(), 0.0);
    std::vector<int> count(d.points.size(), 0);
    for (const auto& loop : d.loops)
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const int a = loop[i], b = loop[(i + 1) % loop.size()];
        const double len = (d.points[a] - d.points[b]).norm();
        sum[a] += len, sum[b] += len, ++count[a], ++count[b];
      }
    std::vector<double> node_sizes(d.points.size());
    for (std::size_t i = 0; i < d.points.size(); ++i)
      node_sizes[i] = count[i] > 0 ? spacing_factor_ * sum[i] / count[i] : analytic_.size_at(d.points[i]);
    return build_residual_size_field(d, node_sizes, &analytic_, cap_, beta_, cancel_);
  }

 private:
  const SizeField2& analytic_;
  double cap_, beta_, spacing_factor_;
  const CancelToken* cancel_;
};

// ---- Local chambers (core/chamber) ---------------------------------------
// A face with chambers is meshed in two chambers: the layered local chambers
// first, then the residual domains they leave, each by the front mesher.
// The residual's loops include the chambers' free edges, so the front
// mesher's smoothing (which fixes every loop node) never moves a chamber
// node.

// The layered chambers' size field seen in a face's chart (chamber_size_field.h).
class ChamberChartSize final : public SizeField2 {
 public:
  ChamberChartSize(const ChamberSizeField& field, const FaceChart& chart) : field_(field), chart_(chart) {}
  double size_at(const Vec2& q) const override { return field_.size_at(chart_.to_3d(q)) / chart_.stretch_at(q); }

 private:
  const ChamberSizeField& field_;
  const FaceChart& chart_;
};

// The face's chambers, from its loop segments.
std::vector<LocalChamber> chambers_of_face(const PreparedSurface& prepared, int face_index, const FaceChart& chart,
                                           const std::vector<std::vector<LoopNode>>& loops,
                                           const FaceLoops& face_loops) {
  if (prepared.sizing.local_controls.empty()) return {};
  std::vector<int> first_point;
  int next = 0;
  for (const auto& loop : loops) first_point.push_back(next), next += static_cast<int>(loop.size());
  const auto segments = find_loop_segments(face_index, loops, prepared.boundary, prepared.virtual_geometry,
                                           prepared.sizing.local_controls);
  const std::vector<Vec2> points(face_loops.domain.points.begin(),
                                 face_loops.domain.points.begin() + face_loops.boundary_nodes);
  return face_chambers(segments, loops, first_point, prepared.virtual_geometry, prepared.sizing.local_controls,
                       chart, points);
}

// A planar mesh with the zone of each triangle and, per point, the control
// whose face-interior source it is (exact 3D position), else -1.
struct ZonedMesh2 {
  TriMesh2 mesh;
  std::vector<Zone> zones;
  std::vector<int> source_of_point;
  // #triangles: which triangles may pair into one quad (same value), -1 for
  // none; a chamber's layer is a group of its own, so its quads stay layered.
  std::vector<int> pair_group;
  // #triangles, or empty: cells of polar-ring chambers, whose split nodes
  // settle_chamber_split_nodes places (the vertex average is wrong for kites).
  std::vector<char> settle;
};

// Appends one residual domain's mesh; its loop (and embedded) points are
// already in `out`, at the indices `global`.
void append_residual(const TriMesh2& m2, const std::vector<int>& global, ZonedMesh2& out) {
  std::vector<int> index(m2.points.size());
  for (std::size_t i = 0; i < m2.points.size(); ++i) {
    if (i < global.size()) {
      index[i] = global[i];
      continue;
    }
    index[i] = static_cast<int>(out.mesh.points.size());
    out.mesh.points.push_back(m2.points[i]);
    out.source_of_point.push_back(-1);
  }
  for (const auto& t : m2.triangles) {
    out.mesh.triangles.push_back({index[t[0]], index[t[1]], index[t[2]]});
    out.zones.push_back(Zone::kResidual);
    out.pair_group.push_back(0);
  }
}

// An interior source whose chamber kept nothing (it sits too close to the
// boundary or another chamber) is embedded in the residual domain holding it,
// as without chambers.
void embed_lost_sources(const std::vector<LocalChamber>& chambers, const ChamberMesh& cm,
                        std::vector<ResidualDomain>& domains, ZonedMesh2& out) {
  std::vector<char> kept(chambers.size(), 0);
  for (int c : cm.chamber_of) kept[c] = 1;
  for (std::size_t c = 0; c < chambers.size(); ++c) {
    if (kept[c] || chambers[c].kind != SourceKind::kFacePoint) continue;
    for (ResidualDomain& rd : domains) {
      auto inside = [&](const std::vector<int>& loop) {
        int w = 0;  // winding number, exact side tests
        const Vec2& q = chambers[c].source;
        for (std::size_t i = 0; i < loop.size(); ++i) {
          const Vec2& a = rd.domain.points[loop[i]];
          const Vec2& b = rd.domain.points[loop[(i + 1) % loop.size()]];
          if (a.y() <= q.y() && b.y() > q.y() && orient2d(a, b, q) == Orientation::kPositive) ++w;
          if (b.y() <= q.y() && a.y() > q.y() && orient2d(a, b, q) == Orientation::kNegative) --w;
        }
        return w != 0;
      };
      bool in = inside(rd.domain.loops[0]);
      for (std::size_t h = 1; in && h < rd.domain.loops.size(); ++h) in = !inside(rd.domain.loops[h]);
      if (!in) continue;
      rd.domain.points.push_back(chambers[c].source);
      rd.point_index.push_back(static_cast<int>(out.mesh.points.size()));
      out.mesh.points.push_back(chambers[c].source);
      out.source_of_point.push_back(chambers[c].control);
      break;
    }
  }
}

absl::StatusOr<ZonedMesh2> mesh_with_chambers(const FaceLoops& loops, const std::vector<LocalChamber>& chambers,
                                              const FaceChart& chart,
                                              const std::vector<std::unique_ptr<FaceChart>>& own_charts,
                                              const ResidualFieldMaker& residual_field, const FrontOptions& front,
                                              const CancelToken* cancel) {
  PlanarDomain face;
  face.points.assign(loops.domain.points.begin(), loops.domain.points.begin() + loops.boundary_nodes);
  face.loops = loops.domain.loops;
  std::vector<ChamberTemplate> templates;
  for (std::size_t i = 0; i < chambers.size(); ++i) {
    const LocalChamber& c = chambers[i];
    auto t = own_charts[i] ? build_chamber_template_in_own_chart(c, face.points, chart, *own_charts[i])
                           : build_chamber_template(c, face.points);
    if (!t.ok())
      return absl::Status(t.status().code(),
                          absl::StrFormat("sizing.local_controls[%d]: %s", c.control, t.status().message()));
    templates.push_back(*std::move(t));
  }
  BICAMERAL_ASSIGN_OR_RETURN(ChamberMesh cm, grow_chambers(face, chambers, templates, GrowOptions{}, cancel));
  // Relaxed chambers, unless their fronts no longer bound simple loops (a
  // front node moved across a narrow notch): then the chambers as laid.
  ChamberMesh relaxed = cm;
  relax_chambers(relaxed, templates);
  auto relaxed_domains = residual_domains(face, relaxed);
  if (relaxed_domains.ok()) cm = std::move(relaxed);
  BICAMERAL_ASSIGN_OR_RETURN(std::vector<ResidualDomain> domains,
                             relaxed_domains.ok() ? std::move(relaxed_domains) : residual_domains(face, cm));
  ZonedMesh2 out;
  out.mesh.points = cm.points;
  out.source_of_point.assign(cm.domain_points, -1);
  out.source_of_point.insert(out.source_of_point.end(), cm.source_of_node.begin(), cm.source_of_node.end());
  for (const auto& t : cm.triangles) out.mesh.triangles.push_back(t);
  out.zones.assign(cm.triangles.size(), Zone::kChamber);
  for (std::size_t t = 0; t < cm.triangles.size(); ++t) {
    out.pair_group.push_back(1 + cm.chamber_of[t] * 4096 + cm.layer_of[t]);
    out.settle.push_back(laid_as_polar_rings(chambers[cm.chamber_of[t]]));
  }
  embed_lost_sources(chambers, cm, domains, out);
  for (const ResidualDomain& rd : domains) {
    BICAMERAL_ASSIGN_OR_RETURN(const ResidualSizeField size, residual_field.make(rd.domain));
    BICAMERAL_ASSIGN_OR_RETURN(const TriMesh2 m2, mesh_planar_domain(rd.domain, size, front, cancel));
    append_residual(m2, rd.point_index, out);
  }
  return out;
}

FaceMesh to_face_mesh_zoned(const TopoFace& face, int face_index, const FaceLoops& loops, const ZonedMesh2& m,
                            const VirtualGeometry& vg, const FaceChart& chart) {
  FaceMesh out;
  out.face_id = face.id;
  out.element_type = ElementType::kTriangle;
  const std::size_t nb = loops.boundary_nodes;
  const std::int64_t base = static_cast<std::int64_t>(face_index + 1) << kFaceIdShift;
  for (std::size_t i = 0; i < m.mesh.points.size(); ++i) {
    if (i < nb) {
      out.node_ids.push_back(loops.node_ids[i]);
      out.nodes.push_back(loops.points3[i]);  // exact, shared with the neighbour face
      continue;
    }
    out.node_ids.push_back(base + static_cast<std::int64_t>(i - nb));
    const int src = m.source_of_point[i];
    out.nodes.push_back(src >= 0 ? vg.sources[src].position : chart.to_3d(m.mesh.points[i]));
  }
  for (const auto& t : m.mesh.triangles) out.elements.insert(out.elements.end(), t.begin(), t.end());
  out.zones = m.zones;
  return out;
}


// ---- All-quad faces (core/residual/split_into_quads.h) -------------------
// A quad face is meshed as a triangle face on the loops of every other
// boundary node, then split into quads (pairs into 4, leftovers into 3). The
// shared discretization gives every sub-edge an even segment count, so a
// loop's even nodes include its vertices and virtual vertices, and each odd
// node is the midpoint the split needs on a coarse boundary segment: the quad
// face uses every shared boundary node and conforms with its neighbours.
// Interior triangle size / quad size. The triangles are right-angled along
// the cross of the nearest loop (FrontOptions::right_angled), legs 2 h like
// the coarse boundary segments: a pair is a square of 2 h and splits into 4
// squares of h. (The equilateral front took 2.3 h: a pair of equilateral
// triangles split into 60/120 rhombi of SJ 0.87, mean SJ 0.89-0.94.)
constexpr double kQuadInteriorFactor = 2.0;
// Least scaled Jacobian of a triangle pair worth merging (0.4-0.7 differ little).
constexpr double kQuadPairMinSj = 0.5;
// Sweeps of settle_chamber_split_nodes (a kite core settles in about 3).
constexpr int kChamberSettlePasses = 6;

struct CoarseLoops {
  std::vector<std::vector<LoopNode>> loops;  // the even nodes of each loop
  std::vector<LoopNode> midpoints;           // odd node after coarse node k, loops flattened in order
};

absl::StatusOr<CoarseLoops> coarsen_loops(const std::vector<std::vector<LoopNode>>& loops, int face_id) {
  CoarseLoops out;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const auto& loop = loops[l];
    // Edges with even counts keep a node's parity whichever way they are
    // used, so parity of its index on its edge must match its loop position.
    for (std::size_t i = 0; i < loop.size(); ++i)
      if (loop.size() % 2 != 0 || loop[i].index % 2 != i % 2)
        return absl::InternalError(absl::StrFormat(
            "face %d: loop %d is not evenly discretized (%d nodes), which the all-quad split needs", face_id, l,
            loop.size()));
    out.loops.emplace_back();
    for (std::size_t i = 0; i < loop.size(); i += 2) {
      out.loops.back().push_back(loop[i]);
      out.midpoints.push_back(loop[i + 1]);
    }
  }
  return out;
}

// The triangle mesh of the coarse loops → the quad face.
absl::StatusOr<FaceMesh> split_face_into_quads(const TopoFace& face, int face_index, const FaceLoops& loops,
                                               const CoarseLoops& coarse, const ZonedMesh2& tri,
                                               const VirtualGeometry& vg, const FaceChart& chart, bool smoothing,
                                               const CancelToken* cancel) {
  const int nb = static_cast<int>(loops.boundary_nodes);
  std::vector<SegmentMidpoint> given;
  given.reserve(coarse.midpoints.size());
  int first = 0;
  for (const auto& loop : coarse.loops) {
    const int n = static_cast<int>(loop.size());
    for (int k = 0; k < n; ++k)
      given.push_back({first + k, first + (k + 1) % n, chart.to_2d(coarse.midpoints[first + k].point)});
    first += n;
  }
  // Triangles pair into quads within their group: the residual, or one layer
  // of one chamber (a ring of triangles becomes a ring of quads).
  const std::vector<int> partner = pair_triangles(tri.mesh, tri.pair_group, kQuadPairMinSj);
  const int nt = static_cast<int>(tri.mesh.points.size());
  // Pinned: the boundary, the sources and every chamber node.
  std::vector<bool> pinned(nt, false);
  for (int i = 0; i < nt; ++i)
    pinned[i] = i < nb || (i < static_cast<int>(tri.source_of_point.size()) && tri.source_of_point[i] >= 0);
  for (std::size_t t = 0; t < tri.mesh.triangles.size(); ++t)
    if (tri.zones[t] == Zone::kChamber)
      for (int v : tri.mesh.triangles[t]) pinned[v] = true;
  BICAMERAL_ASSIGN_OR_RETURN(QuadMesh2 q, split_into_quads(tri.mesh, partner, given, pinned, cancel));
  const int ng = static_cast<int>(given.size());
  // Fixed: the pinned nodes, the given midpoints and every node of a chamber
  // quad (the smoother protects the chambers).
  std::vector<bool> fixed(q.points.size(), false);
  std::copy(pinned.begin(), pinned.end(), fixed.begin());
  std::fill(fixed.begin() + nt, fixed.begin() + nt + ng, true);
  // The split's own nodes inside the chambers (cell centres, midpoints
  // between two chamber cells) are settled once, then fixed with the rest.
  // Only polar-ring cells: the vertex average is right for the lattices'
  // squares and rhombi, and moving their nodes would only trade side length.
  std::vector<bool> settle(q.points.size(), false);
  std::fill(settle.begin() + nt + ng, settle.end(), true);
  for (std::size_t k = 0; k < q.quads.size(); ++k) {
    const int t = q.parent[k];
    const bool chamber = tri.zones[t] == Zone::kChamber;
    const bool polar = chamber && t < static_cast<int>(tri.settle.size()) && tri.settle[t];
    for (int v : q.quads[k]) {
      if (chamber) fixed[v] = true;
      if (!polar) settle[v] = false;
    }
  }
  BICAMERAL_RETURN_IF_ERROR(settle_chamber_split_nodes(q, settle, kChamberSettlePasses, cancel));
  if (smoothing) BICAMERAL_RETURN_IF_ERROR(smooth_quads(q, fixed, 8, cancel));
  for (std::size_t k = 0; k < q.quads.size(); ++k) {
    const auto& Q = q.quads[k];
    if (!(quad_scaled_jacobian2({q.points[Q[0]], q.points[Q[1]], q.points[Q[2]], q.points[Q[3]]}) > 0.0))
      return absl::InternalError(absl::StrFormat("face %d: all-quad split left quad %d inverted", face.id, k));
  }
  FaceMesh out;
  out.face_id = face.id;
  out.element_type = ElementType::kQuad;
  const std::int64_t base = static_cast<std::int64_t>(face_index + 1) << kFaceIdShift;
  std::int64_t next_id = base;
  for (int i = 0; i < static_cast<int>(q.points.size()); ++i) {
    if (i < nb) {
      out.node_ids.push_back(loops.node_ids[i]);
      out.nodes.push_back(loops.points3[i]);
    } else if (i >= nt && i < nt + ng) {
      out.node_ids.push_back(coarse.midpoints[i - nt].id);  // a shared boundary node
      out.nodes.push_back(coarse.midpoints[i - nt].point);
    } else {
      out.node_ids.push_back(next_id++);
      const int src = i < nt ? tri.source_of_point[i] : -1;
      out.nodes.push_back(src >= 0 ? vg.sources[src].position : chart.to_3d(q.points[i]));
    }
  }
  out.elements.reserve(4 * q.quads.size());
  for (const auto& Q : q.quads) out.elements.insert(out.elements.end(), Q.begin(), Q.end());
  out.zones.reserve(q.quads.size());
  for (int p : q.parent) out.zones.push_back(tri.zones[p]);
  return out;
}

// Quality against the size the face was meshed for (a layered chamber's
// field where there is one), fidelity for a curved face.
void measure_into(const PreparedSurface& prepared, const TopoFace& face, const FaceChart& chart,
                  const ChamberSizeField* layered, FaceResult& result, const CancelToken* cancel = nullptr) {
  result.quality = measure_quality(
      result.mesh, [&](const Vec3& p) { return layered ? layered->size_at(p) : prepared.size_field->size_at(p); },
      [&](const Vec3& p) { return chart.normal_at(p); }, cancel);
  if (cancel != nullptr && !cancel->check().ok()) return;
  if (!chart.planar()) {
    result.curved = true;
    result.fidelity = measure_fidelity(prepared.surface, face, result.mesh, chart);
  }
}

}  // namespace

absl::StatusOr<FaceResult> measure_face(const PreparedSurface& prepared, int face_index, FaceMesh mesh) {
  const auto start = std::chrono::steady_clock::now();
  const TopoFace& face = prepared.topology.faces.at(face_index);
  BICAMERAL_ASSIGN_OR_RETURN(const std::unique_ptr<FaceChart> chart, chart_face(prepared.surface, face));
  BICAMERAL_ASSIGN_OR_RETURN(const std::unique_ptr<ChamberSizeField> layered,
                             ChamberSizeField::create(prepared.sizing, prepared.virtual_geometry));
  FaceResult result;
  result.mesh = std::move(mesh);
  measure_into(prepared, face, *chart, layered.get(), result);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

absl::StatusOr<FaceResult> mesh_face(const PreparedSurface& prepared, int face_index, const CancelToken* cancel) {
  const auto start = std::chrono::steady_clock::now();
  if (cancel) BICAMERAL_RETURN_IF_ERROR(cancel->check());
  const TopoFace& face = prepared.topology.faces.at(face_index);
  BICAMERAL_ASSIGN_OR_RETURN(const std::unique_ptr<FaceChart> chart, chart_face(prepared.surface, face));
  BICAMERAL_ASSIGN_OR_RETURN(const auto node_loops, face_loop_nodes(face, prepared.boundary));
  BICAMERAL_RETURN_IF_ERROR(poll(cancel));
  // Quads: triangles on every other boundary node (2 h apart; the interior at
  // kQuadInteriorFactor h), split into quads below.
  const bool quads = prepared.sizing.element_type == ElementType::kQuad;
  const double factor = quads ? 2.0 : 1.0;
  CoarseLoops coarse;
  if (quads) {
    BICAMERAL_ASSIGN_OR_RETURN(coarse, coarsen_loops(node_loops, face.id));
  }
  const auto& mesh_loops = quads ? coarse.loops : node_loops;
  BICAMERAL_ASSIGN_OR_RETURN(FaceLoops loops, face_loops(prepared, face_index, *chart, mesh_loops));
  BICAMERAL_RETURN_IF_ERROR(poll(cancel));

  const ChartSizeField2 size_exact(*prepared.size_field, *chart);
  const ScaledSizeField2 size(size_exact, quads ? kQuadInteriorFactor : 1.0);
  FrontOptions front;
  front.smoothing_passes = prepared.options.smoothing ? 6 : 0;
  front.optimal_delaunay_smoothing = !quads;
  front.right_angled = quads;
  std::vector<LocalChamber> chambers = chambers_of_face(prepared, face_index, *chart, mesh_loops, loops);
  // In a quad face every chamber is laid at twice the size as cells of two
  // triangles that share a layer, pair into one quad and split into 2 x 2:
  // an evenly spaced lattice of right triangles (squares of side s_l; N quad
  // rings are N / 2 lattice layers), or, graded, polar rings on the layer
  // radii (two rows of quads per layer; prepare_surface refused what they
  // do not fit).
  for (LocalChamber& c : chambers) {
    c.size *= factor, c.end_size *= factor;
    if (quads) c.triangle_shape = TriangleShape::kRight, c.quad_cells = true;
    if (quads && !graded_layers(c.layer_function, c.end_size)) c.layer_count /= 2;  // even: prepare_surface checked
  }
  // Layered chambers bring their own spacing (nullptr when there are none).
  BICAMERAL_ASSIGN_OR_RETURN(const std::unique_ptr<ChamberSizeField> layered,
                             ChamberSizeField::create(prepared.sizing, prepared.virtual_geometry));
  std::unique_ptr<ChamberChartSize> layered_exact;
  std::unique_ptr<ScaledSizeField2> layered_size;
  if (layered) {
    layered_exact = std::make_unique<ChamberChartSize>(*layered, *chart);
    layered_size = std::make_unique<ScaledSizeField2>(*layered_exact, factor);
  }

  // The cap of the residual field in chart units: the largest size asked
  // for (s_g, or a reverse control's coarser local size) at the most
  // stretched loop node; the analytic field caps it exactly everywhere.
  double largest = prepared.sizing.global_size;
  for (const LocalControl& c : prepared.sizing.local_controls)
    largest = std::max({largest, c.local_size, c.chamber_end_size});
  double min_stretch = 1.0;
  for (std::size_t i = 0; i < loops.boundary_nodes; ++i)
    min_stretch = std::min(min_stretch, chart->stretch_at(loops.domain.points[i]));
  // In a quad face the bound holds for the quads: sizes and distances in
  // triangle units are kQuadInteriorFactor times larger, so the gradient is
  // too (beta^factor).
  const double beta = std::pow(prepared.sizing.beta > 1.0 ? prepared.sizing.beta : kDefaultBeta,
                               quads ? kQuadInteriorFactor : 1.0);
  const ResidualFieldMaker residual_field(layered_size ? static_cast<const SizeField2&>(*layered_size) : size,
                                          (quads ? kQuadInteriorFactor : 1.0) * largest /
                                              std::max(min_stretch, 1e-12),
                                          beta, quads ? kQuadInteriorFactor / 2 : 1.0, cancel);
  ZonedMesh2 zoned;
  if (chambers.empty()) {
    auto field = residual_field.make(loops.domain);
    if (!field.ok())
      return absl::Status(field.status().code(), absl::StrFormat("face %d: %s", face.id, field.status().message()));
    auto mesh2 = mesh_planar_domain(loops.domain, *field, front, cancel);
    if (!mesh2.ok())
      return absl::Status(mesh2.status().code(), absl::StrFormat("face %d: %s", face.id, mesh2.status().message()));
    zoned.mesh = *std::move(mesh2);
    zoned.zones.assign(zoned.mesh.triangles.size(), Zone::kResidual);
    zoned.pair_group.assign(zoned.mesh.triangles.size(), 0);
    zoned.source_of_point.assign(zoned.mesh.points.size(), -1);
    for (std::size_t k = 0; k < loops.embedded_source.size(); ++k)
      zoned.source_of_point[loops.boundary_nodes + k] = loops.embedded_source[k];
  } else {
    BICAMERAL_ASSIGN_OR_RETURN(const auto own,
                               chamber_charts(prepared.surface, face, *chart, chambers, loops.domain.points, cancel));
    auto m = mesh_with_chambers(loops, chambers, *chart, own, residual_field, front, cancel);
    if (!m.ok())
      return absl::Status(m.status().code(), absl::StrFormat("face %d: %s", face.id, m.status().message()));
    zoned = *std::move(m);
  }
  BICAMERAL_RETURN_IF_ERROR(poll(cancel));
  FaceResult result;
  if (quads) {
    BICAMERAL_ASSIGN_OR_RETURN(result.mesh,
                               split_face_into_quads(face, face_index, loops, coarse, zoned, prepared.virtual_geometry,
                                                     *chart, prepared.options.smoothing, cancel));
  } else {
    result.mesh = to_face_mesh_zoned(face, face_index, loops, zoned, prepared.virtual_geometry, *chart);
  }
  BICAMERAL_RETURN_IF_ERROR(poll(cancel));
  measure_into(prepared, face, *chart, layered.get(), result, cancel);
  BICAMERAL_RETURN_IF_ERROR(poll(cancel));
  BICAMERAL_RETURN_IF_ERROR(check_face_result(prepared, face_index, result));
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace bicameral
