// File: mesh_planar_domain_quads.cpp
#include "core/residual/mesh_planar_domain_quads.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace bicameral {
namespace {

class ScaledSizeField final : public SizeField2 {
 public:
  ScaledSizeField(const SizeField2& base, double factor) : base_(base), factor_(factor) {}
  double size_at(const Vec2& p) const override { return factor_ * base_.size_at(p); }

 private:
  const SizeField2& base_;
  double factor_;
};

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

std::uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

double worst_sj(const QuadMesh2& m, const std::vector<int>& incident) {
  double w = 1.0;
  for (int q : incident) {
    const auto& Q = m.quads[q];
    w = std::min(w, quad_scaled_jacobian2({m.points[Q[0]], m.points[Q[1]], m.points[Q[2]], m.points[Q[3]]}));
  }
  return w;
}

absl::Status smooth_quads(QuadMesh2& m, const std::vector<bool>& fixed, int passes, const CancelToken* cancel) {
  const int n = static_cast<int>(m.points.size());
  std::vector<std::vector<int>> incident(n), neighbours(n);
  for (int q = 0; q < static_cast<int>(m.quads.size()); ++q) {
    for (int k = 0; k < 4; ++k) {
      const int a = m.quads[q][k], b = m.quads[q][(k + 1) % 4];
      incident[a].push_back(q);
      neighbours[a].push_back(b);
      neighbours[b].push_back(a);
    }
  }
  for (auto& v : neighbours) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }
  for (int pass = 0; pass < passes; ++pass) {
    if (cancel != nullptr) {
      if (absl::Status s = cancel->check(); !s.ok()) return s;
    }
    int moved = 0;
    for (int i = 0; i < n; ++i) {
      if (fixed[i] || neighbours[i].empty()) continue;
      if (cancel != nullptr && (i & 4095) == 0) {
        if (absl::Status s = cancel->check(); !s.ok()) return s;
      }
      // Length-weighted centroid: weight |e|, so short edges pull less.
      const Vec2 p = m.points[i];
      Vec2 sum(0.0, 0.0);
      double wsum = 0.0;
      for (int j : neighbours[i]) {
        const double w = (m.points[j] - p).norm();
        sum += w * m.points[j];
        wsum += w;
      }
      if (!(wsum > 0.0)) continue;
      const Vec2 target = sum / wsum;
      const double before = worst_sj(m, incident[i]);
      double step = 1.0;
      for (int tries = 0; tries < 3; ++tries, step *= 0.5) {
        m.points[i] = p + step * (target - p);
        const double after = worst_sj(m, incident[i]);
        if (after > before) break;
        m.points[i] = p;
      }
      if (m.points[i] != p) ++moved;
    }
    if (moved == 0) break;
  }
  return absl::OkStatus();
}

}  // namespace

double quad_scaled_jacobian2(const std::array<Vec2, 4>& q) {
  double w = 1.0;
  for (int k = 0; k < 4; ++k) {
    const Vec2 e1 = q[(k + 1) % 4] - q[k];
    const Vec2 e2 = q[(k + 3) % 4] - q[k];
    const double l = e1.norm() * e2.norm();
    if (!(l > 0.0)) return -1.0;
    w = std::min(w, cross2(e1, e2) / l);
  }
  return w;
}

absl::StatusOr<QuadMesh2> mesh_planar_domain_quads(const PlanarDomain& domain, const SizeField2& size,
                                                   const QuadOptions& options, const CancelToken* cancel) {
  if (!(options.triangle_size_factor > 0.0) || !std::isfinite(options.triangle_size_factor)) {
    return absl::InvalidArgumentError(
        absl::StrCat("QuadOptions.triangle_size_factor must be finite and > 0, got ", options.triangle_size_factor));
  }
  if (options.smoothing_passes < 0 || options.smoothing_passes > 100) {
    return absl::InvalidArgumentError(
        absl::StrCat("QuadOptions.smoothing_passes must be in [0, 100], got ", options.smoothing_passes));
  }
  const ScaledSizeField tri_size(size, options.triangle_size_factor);
  absl::StatusOr<TriMesh2> tri = mesh_planar_domain(domain, tri_size, options.front, cancel);
  if (!tri.ok()) return tri.status();

  QuadMesh2 out;
  out.points = tri->points;
  const std::size_t nt = tri->triangles.size();
  if (out.points.size() + 2 * nt > static_cast<std::size_t>(options.front.max_points)) {
    return absl::ResourceExhaustedError(absl::StrCat("all-quad split needs more than max_points = ",
                                                     options.front.max_points, " nodes"));
  }
  out.points.reserve(out.points.size() + 2 * nt);
  out.quads.reserve(3 * nt);
  std::unordered_map<std::uint64_t, int> midpoint;
  midpoint.reserve(2 * nt);
  std::unordered_map<std::uint64_t, int> edge_uses;
  edge_uses.reserve(2 * nt);
  auto mid = [&](int a, int b) {
    auto [it, inserted] = midpoint.try_emplace(edge_key(a, b), static_cast<int>(out.points.size()));
    // Exact midpoint, the same from either side (a + b is symmetric).
    if (inserted) out.points.push_back(0.5 * (out.points[a] + out.points[b]));
    ++edge_uses[edge_key(a, b)];
    return it->second;
  };
  for (std::size_t t = 0; t < nt; ++t) {
    if (cancel != nullptr && (t & 4095) == 0) {
      if (absl::Status s = cancel->check(); !s.ok()) return s;
    }
    const auto [a, b, c] = tri->triangles[t];
    const int mab = mid(a, b), mbc = mid(b, c), mca = mid(c, a);
    const int g = static_cast<int>(out.points.size());
    out.points.push_back((tri->points[a] + tri->points[b] + tri->points[c]) / 3.0);
    out.quads.push_back({a, mab, g, mca});
    out.quads.push_back({b, mbc, g, mab});
    out.quads.push_back({c, mca, g, mbc});
  }
  // Fixed: the domain's nodes (boundary and embedded) and the midpoints of
  // boundary segments (edges used by one triangle only).
  std::vector<bool> fixed(out.points.size(), false);
  for (std::size_t i = 0; i < domain.points.size(); ++i) fixed[i] = true;
  for (const auto& [key, uses] : edge_uses) {
    if (uses == 1) fixed[midpoint[key]] = true;
  }
  if (absl::Status s = smooth_quads(out, fixed, options.smoothing_passes, cancel); !s.ok()) return s;
  for (std::size_t q = 0; q < out.quads.size(); ++q) {
    const auto& Q = out.quads[q];
    if (!(quad_scaled_jacobian2({out.points[Q[0]], out.points[Q[1]], out.points[Q[2]], out.points[Q[3]]}) > 0.0)) {
      return absl::InternalError(absl::StrCat("all-quad split: quad ", q, " is inverted or degenerate"));
    }
  }
  return out;
}

}  // namespace bicameral
