// File: smooth_seams.cpp
// Element quality in 3D (smallest angle over 60 degrees for triangles, the
// scaled Jacobian for quads, -1 when inverted or folded against the surface),
// node stars, the smoothing sweeps and one flip sweep between them.
#include "core/pipeline/smooth_seams.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/mesh/status_macros.h"
#include "core/quality/quad_metrics.h"
#include "core/quality/triangle_metrics.h"

namespace bicameral {
namespace {

constexpr int kSmoothingPasses = 3;
// An element whose normal is more than this off the surface's is folded.
const double kCosFold = std::cos(60.0 * 3.14159265358979323846 / 180.0);

class SeamMesh {
 public:
  SeamMesh(FaceMesh& mesh, const SeamSurface& surface) : mesh_(mesh), surface_(surface) { rebuild(); }

  int k() const { return mesh_.nodes_per_element(); }
  const std::vector<int>& star(int n) const { return star_[n]; }

  void rebuild() {
    star_.assign(mesh_.nodes.size(), {});
    for (std::size_t e = 0; e < mesh_.element_count(); ++e)
      for (int i = 0; i < k(); ++i) star_[mesh_.elements[e * k() + i]].push_back(static_cast<int>(e));
  }

  Vec3 normal_at(const Vec3& p) const {
    const TriangleGrid3::Hit hit = surface_.grid->nearest(p);
    return hit.triangle < 0 ? Vec3::UnitZ() : (*surface_.normals)[hit.triangle];
  }

  double quality(const std::array<int, 4>& v) const {
    std::array<Vec3, 4> p;
    Vec3 centroid = Vec3::Zero();
    for (int i = 0; i < k(); ++i) centroid += (p[i] = mesh_.nodes[v[i]]);
    const Vec3 reference = normal_at(centroid / k());
    if (k() == 4) {
      const QuadMetrics m = quad_metrics(p, reference);
      return m.degenerate || m.inverted ? -1.0 : m.scaled_jacobian;
    }
    const TriangleMetrics m = triangle_metrics(p[0], p[1], p[2], reference);
    const Vec3 normal = (p[1] - p[0]).cross(p[2] - p[0]);
    if (m.degenerate || m.inverted || normal.dot(reference) < kCosFold * normal.norm()) return -1.0;
    return m.min_angle_deg / 60.0;
  }
  double element_quality(int e) const {
    std::array<int, 4> v{};
    for (int i = 0; i < k(); ++i) v[i] = mesh_.elements[e * k() + i];
    return quality(v);
  }

  // Worst and summed quality of a node's elements.
  std::pair<double, double> star_quality(int n) const {
    double worst = 2, sum = 0;
    for (int e : star_[n]) {
      const double q = element_quality(e);
      worst = std::min(worst, q), sum += q;
    }
    return {worst, sum};
  }

  // The node's neighbours along element sides.
  std::vector<int> neighbours(int n) const {
    std::vector<int> out;
    for (int e : star_[n])
      for (int i = 0; i < k(); ++i)
        if (mesh_.elements[e * k() + i] == n) {
          out.push_back(mesh_.elements[e * k() + (i + 1) % k()]);
          out.push_back(mesh_.elements[e * k() + (i + k() - 1) % k()]);
        }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  bool try_move(int n, const Vec3& to) {
    const Vec3 from = mesh_.nodes[n];
    const auto [worst, sum] = star_quality(n);
    mesh_.nodes[n] = surface_.grid->nearest(to).closest.point;
    const auto [new_worst, new_sum] = star_quality(n);
    if (new_worst >= worst && (new_worst > worst || new_sum > sum)) return true;
    mesh_.nodes[n] = from;
    return false;
  }

  absl::Status smooth(const std::vector<char>& movable, const CancelToken* cancel) {
    for (int pass = 0; pass < kSmoothingPasses; ++pass)
      for (std::size_t n = 0; n < mesh_.nodes.size(); ++n) {
        if (cancel != nullptr && (n & 255) == 0) BICAMERAL_RETURN_IF_ERROR(cancel->check());
        if (!movable[n] || star_[n].empty()) continue;
        const Vec3& p = mesh_.nodes[n];
        Vec3 sum = Vec3::Zero();
        double weight = 0;
        for (int m : neighbours(static_cast<int>(n))) {
          const double w = (mesh_.nodes[m] - p).norm();
          sum += w * mesh_.nodes[m], weight += w;
        }
        if (!(weight > 0)) continue;
        const Vec3 target = sum / weight;
        if (!try_move(static_cast<int>(n), target)) try_move(static_cast<int>(n), 0.5 * (p + target));
      }
    return absl::OkStatus();
  }

  // One sweep of flips of the triangle pairs across edges at a seam node.
  absl::Status flip(const std::vector<char>& seam, const CancelToken* cancel) {
    std::vector<char> changed(mesh_.element_count(), 0);
    for (std::size_t n = 0; n < mesh_.nodes.size(); ++n) {
      if (cancel != nullptr && (n & 255) == 0) BICAMERAL_RETURN_IF_ERROR(cancel->check());
      if (!seam[n]) continue;
      const std::vector<int> around = star_[n];
      for (int t : around) flip_across(static_cast<int>(n), t, changed);
    }
    return absl::OkStatus();
  }

 private:
  // Flips the side of triangle t that leaves node u forwards, if it helps.
  bool flip_across(int u, int t, std::vector<char>& changed) {
    if (changed[t] || mesh_.zones[t] != Zone::kResidual) return false;
    const int* a_t = &mesh_.elements[3 * t];
    int i = 0;
    while (a_t[i] != u) ++i;
    const int v = a_t[(i + 1) % 3], a = a_t[(i + 2) % 3];
    int other = -1, b = -1;
    for (int s : star_[u]) {
      if (s == t) continue;
      const int* q = &mesh_.elements[3 * s];
      for (int j = 0; j < 3; ++j)
        if (q[j] == v && q[(j + 1) % 3] == u) other = s, b = q[(j + 2) % 3];
    }
    if (other < 0 || changed[other] || mesh_.zones[other] != Zone::kResidual || a == b) return false;
    for (int s : star_[a])  // the new side must not exist already
      for (int j = 0; j < 3; ++j)
        if (mesh_.elements[3 * s + j] == b) return false;
    const double before = std::min(element_quality(t), element_quality(other));
    const std::array<int, 4> t1 = {u, b, a, 0}, t2 = {b, v, a, 0};
    const double after = std::min(quality(t1), quality(t2));
    if (!(after > before + 1e-9)) return false;
    for (int j = 0; j < 3; ++j) mesh_.elements[3 * t + j] = t1[j], mesh_.elements[3 * other + j] = t2[j];
    changed[t] = changed[other] = 1;
    // The stars of the four nodes: u keeps t only, v keeps other only, a and
    // b now have both.
    const auto drop = [&](int node, int e) {
      auto& st = star_[node];
      st.erase(std::remove(st.begin(), st.end(), e), st.end());
    };
    drop(u, other), drop(v, t);
    star_[a].push_back(other), star_[b].push_back(t);
    return true;
  }

  FaceMesh& mesh_;
  SeamSurface surface_;
  std::vector<std::vector<int>> star_;
};

}  // namespace

absl::Status smooth_seams(FaceMesh& mesh, const std::vector<char>& movable, const std::vector<char>& seam,
                          const SeamSurface& surface, const CancelToken* cancel) {
  if (mesh.zones.size() < mesh.element_count()) mesh.zones.resize(mesh.element_count(), Zone::kResidual);
  SeamMesh m(mesh, surface);
  BICAMERAL_RETURN_IF_ERROR(m.smooth(movable, cancel));
  if (mesh.element_type == ElementType::kTriangle) {
    BICAMERAL_RETURN_IF_ERROR(m.flip(seam, cancel));
    BICAMERAL_RETURN_IF_ERROR(m.smooth(movable, cancel));
  }
  return absl::OkStatus();
}

}  // namespace bicameral
