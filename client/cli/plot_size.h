// File: plot_size.h
// `bicameral plot-size INPUT --line X0,Y0,Z0:X1,Y1,Z1 [sizing flags] --svg F`:
// element size along a line (the paper's Fig. 20), for the request and for
// an H-shock-only field from the same sources, each twice:
//   * the analytic target: for the request, the core's SourceSizeField of
//     prepare_surface (what the mesher is asked for); for H-shock only,
//     h(p) = min(s_g, min_k (s_l,k + ln(beta)·|p − source_k|)) over the
//     refining controls (the continuum limit of beta-grading, hshock.h);
//   * the realized mesh: lengths of the mesh edges near the line (midpoint
//     within half the edge's own length of it), and their median in bins
//     along the line. The H-shock-only mesh is the same request with each
//     refining control turned into scheme=immediate with R = s_l (the
//     closest the request grammar comes to a pure H-shock source; a
//     coarser-than-s_g control is dropped, since beta-grading alone cannot
//     raise a size above s_g).
// It also says where each curve first reaches 90% of s_g (the paper's
// claim for the staged law), on stdout and, with --json, in a file.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "bicameral/v1/mesher.pb.h"
#include "core/geom/vec.h"
#include "core/mesh/face_mesh.h"
#include "core/mesh/surface.h"
#include "core/pipeline/prepare_surface.h"

namespace bicameral {

// A straight line from `from` to `to`, or, with a path, the polyline of the
// line's projection onto the input surface (on_surface): distances are then
// taken along the surface, as the diagonal of a curved plate needs.
struct SizeLine {
  Vec3 from = Vec3::Zero(), to = Vec3::Zero();
  std::vector<Vec3> path;  // empty: the straight line
  double length() const;
  Vec3 point_at(double along) const;
  // The distance along the line of the point of it nearest to p, and p's
  // distance to it.
  void project(const Vec3& p, double* along, double* distance) const;
};

// The line's projection onto the surface, sampled at `samples` points (the
// path of a SizeLine), its ends where the line's ends project.
SizeLine on_surface(const SizeLine& line, const Surface& surface, int samples = 400);

// Parses "X0,Y0,Z0:X1,Y1,Z1" (two distinct finite points).
absl::StatusOr<SizeLine> parse_size_line(const std::string& text);

// One mesh edge near the line: its position along the line (distance from
// `from` of the projection of its midpoint) and its length.
struct EdgeSample {
  double along = 0;
  double length = 0;
};

// The unique edges (by global node id; an edge shared by two faces counts
// once) whose midpoint projects onto the segment and lies within
// band_factor × the edge's own length of it, sorted by `along`.
std::vector<EdgeSample> edges_near_line(const std::vector<FaceMesh>& faces, const SizeLine& line,
                                        double band_factor = 0.5);

// (bin centre, median length) for every bin of width `bin` in [0, length]
// that holds a sample.
std::vector<std::array<double, 2>> binned_median(const std::vector<EdgeSample>& samples, double length,
                                                 double bin);

// The first abscissa at which the curve (x ascending) is >= level, linearly
// interpolated between its points; NaN when it never gets there.
double first_reach(const std::vector<std::array<double, 2>>& curve, double level);

// The H-shock-only size from the prepared request's sources (see above).
// beta: the gradation bound (0: the request's).
double hshock_only_size(const PreparedSurface& prepared, const Vec3& p, double beta = 0);

// The second, gentler H-shock field the plot draws (issue 21 item 7: the
// staged law reaches s_g sooner than H-shock alone at this beta, not at 1.4).
inline constexpr double kGentleBeta = 1.2;

// The request with every refining control made H-shock only (see above).
v1::MeshRequest hshock_only_request(const v1::MeshRequest& request);

struct SizePlotOptions {
  SizeLine line;
  std::string svg;      // required
  std::string json;     // optional: the reach distances and the curves
  int threads = 0;      // embedded meshing, 0 = one per core
  double bin = 0;       // median bin width; 0 = line length / 80
  int samples = 400;    // analytic samples along the line
  std::string title;    // e.g. the input file
  bool on_surface = false;  // follow the line's projection onto the input (SizeLine::path)
};

// What plot-size measured: where each curve first reaches 0.9 s_g (NaN if
// never), along the line from its start.
struct SizePlotResult {
  double global_size = 0;
  double reach_target = NAN, reach_mesh = NAN, reach_hshock_target = NAN, reach_hshock_mesh = NAN;
  double reach_gentle_target = NAN;  // H-shock only at kGentleBeta
  std::size_t mesh_edges = 0, hshock_mesh_edges = 0;  // edge samples near the line
  std::size_t mesh_elements = 0, hshock_mesh_elements = 0;
};

// Meshes the request and its H-shock-only twin in-process, samples both and
// both analytic fields along the line, draws the SVG (and writes the JSON).
absl::StatusOr<SizePlotResult> run_plot_size(const v1::MeshRequest& request, const SizePlotOptions& options);

}  // namespace bicameral
