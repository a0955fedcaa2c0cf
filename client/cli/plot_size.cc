// File: plot_size.cc
#include "client/cli/plot_size.h"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <tuple>

#include <nlohmann/json.hpp>

#include "absl/strings/numbers.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "api/convert.h"
#include "client/cli/run_mesh.h"
#include "core/flatten/triangle_grid3.h"
#include "core/mesh/status_macros.h"

namespace bicameral {
namespace {

absl::StatusOr<Vec3> parse_point(const std::string& all, const std::string& text) {
  std::vector<std::string> parts = absl::StrSplit(text, ',');
  Vec3 p;
  if (parts.size() != 3 || !absl::SimpleAtod(parts[0], &p.x()) || !absl::SimpleAtod(parts[1], &p.y()) ||
      !absl::SimpleAtod(parts[2], &p.z()) || !p.allFinite())
    return absl::InvalidArgumentError(absl::StrFormat("--line %s: '%s' is not three numbers X,Y,Z", all, text));
  return p;
}

// Analytic curve sampled along the line: (distance along, size).
using Curve = std::vector<std::array<double, 2>>;

template <typename Field>
Curve sample_curve(const SizeLine& line, int samples, const Field& field) {
  Curve out;
  const double length = line.length();
  for (int i = 0; i <= samples; ++i) {
    const double along = length * i / samples;
    out.push_back({along, field(line.point_at(along))});
  }
  return out;
}

// ---- drawing ---------------------------------------------------------------

constexpr double kWidth = 900, kHeight = 560, kLeft = 70, kRight = 30, kTop = 110, kBottom = 60;

struct Axes {
  double x_max, y_max;
  double px(double x) const { return kLeft + (kWidth - kLeft - kRight) * x / x_max; }
  double py(double y) const { return kHeight - kBottom - (kHeight - kTop - kBottom) * y / y_max; }
};

void text(cairo_t* cr, double x, double y, const std::string& s, double size = 11) {
  cairo_set_font_size(cr, size);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, s.c_str());
}

void polyline(cairo_t* cr, const Axes& a, const Curve& c) {
  for (std::size_t i = 0; i < c.size(); ++i) (i ? cairo_line_to : cairo_move_to)(cr, a.px(c[i][0]), a.py(c[i][1]));
  cairo_stroke(cr);
}

void dots(cairo_t* cr, const Axes& a, const std::vector<EdgeSample>& s, double r) {
  for (const EdgeSample& e : s) {
    cairo_arc(cr, a.px(e.along), a.py(e.length), r, 0, 2 * M_PI);
    cairo_fill(cr);
  }
}

void vertical(cairo_t* cr, const Axes& a, double x) {
  if (!std::isfinite(x)) return;
  cairo_move_to(cr, a.px(x), a.py(0));
  cairo_line_to(cr, a.px(x), a.py(a.y_max));
  cairo_stroke(cr);
}

// 1, 2 or 5 times a power of ten, at least `raw`.
double nice_step(double raw) {
  if (!(raw > 0) || !std::isfinite(raw)) return 1;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

std::string at(double x) { return std::isfinite(x) ? absl::StrFormat("%.2f", x) : std::string("never"); }

struct Drawing {
  std::string title;
  SizeLine line;
  double global_size, beta, level;
  Curve target, hshock_target, gentle_target, mesh_median, hshock_median;
  std::vector<EdgeSample> mesh, hshock_mesh;
  const SizePlotResult* result;
};

// Frame, ticks, axis labels and the title.
void draw_frame(cairo_t* cr, const Axes& a, const Drawing& d) {
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, a.px(0), a.py(a.y_max), a.px(a.x_max) - a.px(0), a.py(0) - a.py(a.y_max));
  cairo_stroke(cr);
  const double xs = nice_step(a.x_max / 6), ys = nice_step(a.y_max / 6);
  for (double x = 0; x <= a.x_max * (1 + 1e-9); x += xs) {
    cairo_move_to(cr, a.px(x), a.py(0));
    cairo_line_to(cr, a.px(x), a.py(0) + 4);
    cairo_stroke(cr);
    text(cr, a.px(x) - 10, a.py(0) + 16, absl::StrFormat("%g", x), 10);
  }
  for (double y = 0; y <= a.y_max * (1 + 1e-9); y += ys) {
    cairo_move_to(cr, a.px(0) - 4, a.py(y));
    cairo_line_to(cr, a.px(0), a.py(y));
    cairo_stroke(cr);
    text(cr, a.px(0) - 36, a.py(y) + 4, absl::StrFormat("%g", y), 10);
  }
  const Vec3 &p0 = d.line.from, &p1 = d.line.to;
  text(cr, a.px(0) + 120, kHeight - 20,
       absl::StrFormat(d.line.path.empty() ? "distance along the line from (%.4g, %.4g, %.4g) to (%.4g, %.4g, %.4g)"
                                            : "distance along the surface under the line from (%.4g, %.4g, %.4g) to "
                                              "(%.4g, %.4g, %.4g)",
                       p0.x(), p0.y(),
                       p0.z(), p1.x(), p1.y(), p1.z()));
  cairo_save(cr);
  cairo_move_to(cr, 22, a.py(a.y_max / 2) + 60);
  cairo_rotate(cr, -M_PI / 2);
  cairo_set_font_size(cr, 11);
  cairo_show_text(cr, "element size (edge length)");
  cairo_restore(cr);
  text(cr, kLeft, 20, d.title, 13);

}

// The 0.9 s_g level, the realized edges (dots and binned medians), the
// analytic targets and where each reaches 0.9 s_g.
void draw_curves(cairo_t* cr, const Axes& a, const Drawing& d) {
  // 0.9 s_g and s_g.
  const double dash[] = {5, 4};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
  cairo_move_to(cr, a.px(0), a.py(d.level));
  cairo_line_to(cr, a.px(a.x_max), a.py(d.level));
  cairo_stroke(cr);
  text(cr, a.px(a.x_max) - 60, a.py(d.level) + 12, "0.9 s_g", 10);
  cairo_set_dash(cr, nullptr, 0, 0);

  const double blue[] = {0.10, 0.30, 0.80}, orange[] = {0.90, 0.45, 0.05};
  // Realized edges: light dots, then their binned medians.
  cairo_set_source_rgba(cr, orange[0], orange[1], orange[2], 0.35);
  dots(cr, a, d.hshock_mesh, 1.6);
  cairo_set_source_rgba(cr, blue[0], blue[1], blue[2], 0.35);
  dots(cr, a, d.mesh, 1.6);
  const double dot_dash[] = {2, 3};
  cairo_set_line_width(cr, 1.6);
  cairo_set_dash(cr, dot_dash, 2, 0);
  cairo_set_source_rgb(cr, orange[0], orange[1], orange[2]);
  polyline(cr, a, d.hshock_median);
  cairo_set_source_rgb(cr, blue[0], blue[1], blue[2]);
  polyline(cr, a, d.mesh_median);
  cairo_set_dash(cr, nullptr, 0, 0);
  // Analytic targets.
  cairo_set_line_width(cr, 2.2);
  cairo_set_source_rgb(cr, orange[0], orange[1], orange[2]);
  polyline(cr, a, d.hshock_target);
  const double long_dash[] = {9, 4};
  cairo_set_dash(cr, long_dash, 2, 0);
  polyline(cr, a, d.gentle_target);
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_set_source_rgb(cr, blue[0], blue[1], blue[2]);
  polyline(cr, a, d.target);
  // Where each target reaches 0.9 s_g.
  cairo_set_line_width(cr, 0.8);
  cairo_set_dash(cr, dash, 2, 0);
  cairo_set_source_rgb(cr, blue[0], blue[1], blue[2]);
  vertical(cr, a, d.result->reach_target);
  cairo_set_source_rgb(cr, orange[0], orange[1], orange[2]);
  vertical(cr, a, d.result->reach_hshock_target);
  cairo_set_dash(cr, nullptr, 0, 0);

}

// The legend, above the plot, never over data.
void draw_legend(cairo_t* cr, const Drawing& d) {
  const double blue[] = {0.10, 0.30, 0.80}, orange[] = {0.90, 0.45, 0.05};
  const SizePlotResult& r = *d.result;
  auto entry = [&](double y, const double* rgb, bool line, const std::string& label) {
    cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
    if (line) {
      cairo_set_line_width(cr, 2.2);
      cairo_move_to(cr, kLeft, y - 4);
      cairo_line_to(cr, kLeft + 24, y - 4);
      cairo_stroke(cr);
    } else {
      cairo_arc(cr, kLeft + 12, y - 4, 2.5, 0, 2 * M_PI);
      cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, kLeft + 32, y, label, 10.5);
  };
  entry(40, blue, true,
        absl::StrFormat("request: analytic target (core SourceSizeField); reaches 0.9 s_g at %s", at(r.reach_target)));
  entry(55, blue, false,
        absl::StrFormat("request: realized edge lengths near the line (%d edges, %d elements), dotted = bin median; "
                        "median reaches 0.9 s_g at %s",
                        r.mesh_edges, r.mesh_elements, at(r.reach_mesh)));
  entry(70, orange, true,
        absl::StrFormat("H-shock only: min(s_g, s_l + ln(beta)·d), beta %.3g; reaches 0.9 s_g at %s; long dashes: "
                        "beta %.3g, at %s",
                        d.beta, at(r.reach_hshock_target), kGentleBeta, at(r.reach_gentle_target)));
  entry(85, orange, false,
        absl::StrFormat("H-shock only: realized (controls as scheme=immediate, R = s_l; %d edges, %d elements); "
                        "median reaches 0.9 s_g at %s",
                        r.hshock_mesh_edges, r.hshock_mesh_elements, at(r.reach_hshock_mesh)));
  text(cr, kLeft, 100, absl::StrFormat("s_g = %.4g; edges sampled: midpoint within half its own length of the line", d.global_size), 10);

}

absl::Status draw_svg(const std::string& path, const Drawing& d) {
  double y_max = d.global_size;
  for (const auto* c : {&d.target, &d.hshock_target})
    for (const auto& p : *c) y_max = std::max(y_max, p[1]);
  for (const auto* s : {&d.mesh, &d.hshock_mesh})
    for (const auto& e : *s) y_max = std::max(y_max, e.length);
  const Axes a{std::max(d.line.length(), 1e-300), 1.1 * y_max};
  cairo_surface_t* surface = cairo_svg_surface_create(path.c_str(), kWidth, kHeight);
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surface);
    return absl::PermissionDeniedError(absl::StrFormat("--svg %s: cannot write", path));
  }
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);

  draw_frame(cr, a, d);
  draw_curves(cr, a, d);
  draw_legend(cr, d);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS)
    return absl::DataLossError(absl::StrFormat("--svg %s: %s", path, cairo_status_to_string(status)));
  return absl::OkStatus();
}

nlohmann::json curve_json(const Curve& c) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : c) out.push_back({p[0], p[1]});
  return out;
}

nlohmann::json reach_json(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

}  // namespace

double SizeLine::length() const {
  double sum = path.empty() ? (to - from).norm() : 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) sum += (path[i] - path[i - 1]).norm();
  return sum;
}

Vec3 SizeLine::point_at(double along) const {
  if (path.empty()) return from + std::clamp(along / length(), 0.0, 1.0) * (to - from);
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double l = (path[i] - path[i - 1]).norm();
    if (along <= l || i + 1 == path.size()) return path[i - 1] + std::clamp(l > 0 ? along / l : 0.0, 0.0, 1.0) * (path[i] - path[i - 1]);
    along -= l;
  }
  return path.empty() ? from : path.front();
}

void SizeLine::project(const Vec3& p, double* along, double* distance) const {
  const std::vector<Vec3> ends = {from, to};
  const std::vector<Vec3>& points = path.empty() ? ends : path;
  double start = 0;
  *distance = INFINITY;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Vec3 d = points[i] - points[i - 1];
    const double l2 = d.squaredNorm();
    const double t = l2 > 0 ? std::clamp((p - points[i - 1]).dot(d) / l2, 0.0, 1.0) : 0.0;
    const double off = (p - (points[i - 1] + t * d)).norm();
    if (off < *distance) *distance = off, *along = start + t * std::sqrt(l2);
    start += std::sqrt(l2);
  }
}

SizeLine on_surface(const SizeLine& line, const Surface& surface, int samples) {
  const TriangleGrid3 grid(surface.nodes, surface.triangles);
  SizeLine out = line;
  out.path.clear();
  for (int i = 0; i <= samples; ++i) {
    const Vec3 q = grid.nearest(line.from + (line.to - line.from) * (static_cast<double>(i) / samples)).closest.point;
    if (out.path.empty() || q != out.path.back()) out.path.push_back(q);
  }
  return out;
}

absl::StatusOr<SizeLine> parse_size_line(const std::string& text) {
  std::vector<std::string> ends = absl::StrSplit(text, ':');
  if (ends.size() != 2)
    return absl::InvalidArgumentError(absl::StrFormat("--line %s: not X0,Y0,Z0:X1,Y1,Z1", text));
  SizeLine line;
  BICAMERAL_ASSIGN_OR_RETURN(line.from, parse_point(text, ends[0]));
  BICAMERAL_ASSIGN_OR_RETURN(line.to, parse_point(text, ends[1]));
  if (!(line.length() > 0)) return absl::InvalidArgumentError(absl::StrFormat("--line %s: the two ends coincide", text));
  return line;
}

std::vector<EdgeSample> edges_near_line(const std::vector<FaceMesh>& faces, const SizeLine& line,
                                        double band_factor) {
  const double length = line.length();
  // (smaller id, larger id, sample) so that shared edges count once.
  std::vector<std::tuple<std::int64_t, std::int64_t, EdgeSample>> found;
  for (const FaceMesh& face : faces) {
    const int k = face.nodes_per_element();
    const bool ids = face.node_ids.size() == face.nodes.size();
    const std::int64_t offset = ids ? 0 : (static_cast<std::int64_t>(face.face_id) << 40);
    for (std::size_t e = 0; e < face.element_count(); ++e)
      for (int c = 0; c < k; ++c) {
        const int i = face.elements[e * k + c], j = face.elements[e * k + (c + 1) % k];
        if (i < 0 || j < 0 || static_cast<std::size_t>(std::max(i, j)) >= face.nodes.size()) continue;
        const Vec3 &a = face.nodes[i], &b = face.nodes[j];
        const double l = (b - a).norm();
        double along = 0, off = 0;
        line.project(0.5 * (a + b), &along, &off);
        // The ends' neighbourhoods beyond them project onto the ends: not on the line.
        if (!(along > 0 && along < length) || off > band_factor * l) continue;
        std::int64_t ia = ids ? face.node_ids[i] : offset + i, ib = ids ? face.node_ids[j] : offset + j;
        if (ia > ib) std::swap(ia, ib);
        found.emplace_back(ia, ib, EdgeSample{along, l});
      }
  }
  std::sort(found.begin(), found.end(), [](const auto& x, const auto& y) {
    return std::tie(std::get<0>(x), std::get<1>(x)) < std::tie(std::get<0>(y), std::get<1>(y));
  });
  std::vector<EdgeSample> out;
  for (std::size_t i = 0; i < found.size(); ++i)
    if (i == 0 || std::get<0>(found[i]) != std::get<0>(found[i - 1]) ||
        std::get<1>(found[i]) != std::get<1>(found[i - 1]))
      out.push_back(std::get<2>(found[i]));
  std::sort(out.begin(), out.end(), [](const EdgeSample& x, const EdgeSample& y) { return x.along < y.along; });
  return out;
}

std::vector<std::array<double, 2>> binned_median(const std::vector<EdgeSample>& samples, double length,
                                                 double bin) {
  std::vector<std::array<double, 2>> out;
  if (!(bin > 0) || !(length > 0)) return out;
  const int bins = std::max(1, static_cast<int>(std::ceil(length / bin)));
  std::vector<std::vector<double>> values(bins);
  for (const EdgeSample& s : samples)
    values[std::clamp(static_cast<int>(s.along / bin), 0, bins - 1)].push_back(s.length);
  for (int b = 0; b < bins; ++b) {
    auto& v = values[b];
    if (v.empty()) continue;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    double median = v[v.size() / 2];
    if (v.size() % 2 == 0) median = 0.5 * (median + *std::max_element(v.begin(), v.begin() + v.size() / 2));
    out.push_back({(b + 0.5) * bin, median});
  }
  return out;
}

double first_reach(const std::vector<std::array<double, 2>>& curve, double level) {
  for (std::size_t i = 0; i < curve.size(); ++i) {
    if (curve[i][1] < level) continue;
    if (i == 0) return curve[0][0];
    const auto &p = curve[i - 1], &q = curve[i];
    return p[0] + (q[0] - p[0]) * (level - p[1]) / (q[1] - p[1]);
  }
  return NAN;
}

double hshock_only_size(const PreparedSurface& prepared, const Vec3& p, double beta) {
  const double sg = prepared.sizing.global_size, slope = std::log(beta > 1 ? beta : prepared.sizing.beta);
  double h = sg;
  const auto& vg = prepared.virtual_geometry;
  for (std::size_t k = 0; k < vg.sources.size() && k < vg.laws.size(); ++k) {
    const double sl = vg.laws[k].params().local_size;
    if (sl >= sg) continue;  // beta-grading alone never raises a size
    h = std::min(h, sl + slope * (p - vg.sources[k].position).norm());
  }
  return h;
}

v1::MeshRequest hshock_only_request(const v1::MeshRequest& request) {
  v1::MeshRequest out = request;
  auto* sizing = out.mutable_sizing();
  sizing->clear_local_controls();
  for (const v1::LocalControl& c : request.sizing().local_controls()) {
    if (c.local_size() >= request.sizing().global_size()) continue;
    v1::LocalControl h = c;
    h.set_scheme(v1::TRANSITION_SCHEME_IMMEDIATE);
    h.set_radius(c.local_size());
    h.clear_size_function();
    h.clear_layers();
    *sizing->add_local_controls() = h;
  }
  out.set_request_id(request.request_id().empty() ? "plot-size-hshock" : request.request_id() + "-hshock");
  return out;
}

absl::StatusOr<SizePlotResult> run_plot_size(const v1::MeshRequest& request, const SizePlotOptions& options) {
  if (options.svg.empty()) return absl::InvalidArgumentError("plot-size: give --svg FILE");
  // The analytic fields, from the same preparation the mesher runs.
  BICAMERAL_ASSIGN_OR_RETURN(Surface surface, surface_from_proto(request.surface()));
  const SizeLine line = options.on_surface ? on_surface(options.line, surface) : options.line;
  BICAMERAL_ASSIGN_OR_RETURN(SizingRequest sizing, sizing_from_proto(request.sizing()));
  BICAMERAL_ASSIGN_OR_RETURN(MeshOptions mesh_options, options_from_proto(request));
  BICAMERAL_ASSIGN_OR_RETURN(auto prepared,
                             prepare_surface(std::move(surface), std::move(sizing), mesh_options, PipelineLimits{}));
  const int samples = std::max(10, options.samples);
  Drawing d;
  d.title = options.title.empty() ? std::string("element size along a line") : options.title;
  d.line = line;
  d.global_size = prepared->sizing.global_size;
  d.beta = prepared->sizing.beta;
  d.level = 0.9 * d.global_size;
  d.target = sample_curve(line, samples, [&](const Vec3& p) { return prepared->size_field->size_at(p); });
  d.hshock_target = sample_curve(line, samples, [&](const Vec3& p) { return hshock_only_size(*prepared, p); });
  d.gentle_target =
      sample_curve(line, samples, [&](const Vec3& p) { return hshock_only_size(*prepared, p, kGentleBeta); });

  // The realized meshes.
  BICAMERAL_ASSIGN_OR_RETURN(MeshOutcome mesh, mesh_embedded(request, options.threads, nullptr));
  BICAMERAL_ASSIGN_OR_RETURN(MeshOutcome hshock, mesh_embedded(hshock_only_request(request), options.threads, nullptr));
  const double bin = options.bin > 0 ? options.bin : line.length() / 80;
  d.mesh = edges_near_line(mesh.faces, line);
  d.hshock_mesh = edges_near_line(hshock.faces, line);
  d.mesh_median = binned_median(d.mesh, line.length(), bin);
  d.hshock_median = binned_median(d.hshock_mesh, line.length(), bin);

  SizePlotResult r;
  r.global_size = d.global_size;
  r.reach_target = first_reach(d.target, d.level);
  r.reach_hshock_target = first_reach(d.hshock_target, d.level);
  r.reach_gentle_target = first_reach(d.gentle_target, d.level);
  r.reach_mesh = first_reach(d.mesh_median, d.level);
  r.reach_hshock_mesh = first_reach(d.hshock_median, d.level);
  r.mesh_edges = d.mesh.size();
  r.hshock_mesh_edges = d.hshock_mesh.size();
  r.mesh_elements = mesh.summary.elements();
  r.hshock_mesh_elements = hshock.summary.elements();
  d.result = &r;
  BICAMERAL_RETURN_IF_ERROR(draw_svg(options.svg, d));

  if (!options.json.empty()) {
    nlohmann::json j;
    j["line"] = {{line.from.x(), line.from.y(), line.from.z()}, {line.to.x(), line.to.y(), line.to.z()}};
    j["global_size"] = d.global_size;
    j["beta"] = d.beta;
    j["level"] = d.level;
    j["bin"] = bin;
    j["reach_target"] = reach_json(r.reach_target);
    j["reach_mesh"] = reach_json(r.reach_mesh);
    j["reach_hshock_target"] = reach_json(r.reach_hshock_target);
    j["gentle_beta"] = kGentleBeta;
    j["reach_gentle_target"] = reach_json(r.reach_gentle_target);
    j["reach_hshock_mesh"] = reach_json(r.reach_hshock_mesh);
    j["mesh_elements"] = r.mesh_elements;
    j["hshock_mesh_elements"] = r.hshock_mesh_elements;
    j["target"] = curve_json(d.target);
    j["hshock_target"] = curve_json(d.hshock_target);
    j["gentle_target"] = curve_json(d.gentle_target);
    j["mesh_median"] = curve_json(d.mesh_median);
    j["hshock_mesh_median"] = curve_json(d.hshock_median);
    std::ofstream out(options.json);
    if (!out) return absl::PermissionDeniedError(absl::StrFormat("--json %s: cannot write", options.json));
    out << j.dump(1) << "\n";
    if (!out) return absl::DataLossError(absl::StrFormat("--json %s: write failed", options.json));
  }
  return r;
}

}  // namespace bicameral
