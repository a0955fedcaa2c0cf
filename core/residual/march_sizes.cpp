// File: march_sizes.cpp
// Dijkstra-ordered gradient limiting with triangle updates (see
// march_sizes.h).
#include "core/residual/march_sizes.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <queue>
#include <utility>

#include "absl/strings/str_cat.h"
#include "core/mesh/status_macros.h"
#include "core/residual/hopf_lax.h"

namespace bicameral {
namespace {

// Incident triangles of every vertex, CSR.
void vertex_triangles(const BackgroundMesh& m, std::vector<int>* start, std::vector<int>* items) {
  const std::size_t n = m.points.size();
  start->assign(n + 1, 0);
  for (const auto& t : m.triangles)
    for (int v : t) ++(*start)[v + 1];
  for (std::size_t v = 0; v < n; ++v) (*start)[v + 1] += (*start)[v];
  items->resize((*start)[n]);
  std::vector<int> fill(start->begin(), start->end() - 1);
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (int v : m.triangles[t]) (*items)[fill[v]++] = static_cast<int>(t);
}

}  // namespace

absl::Status march_sizes(const BackgroundMesh& mesh, double gradient, std::vector<double>* sizes,
                         const CancelToken* cancel, const std::vector<double>* scale) {
  std::vector<double>& h = *sizes;
  const std::size_t n = mesh.points.size();
  if (h.size() != n) return absl::InvalidArgumentError(absl::StrCat("march_sizes: ", h.size(), " sizes for ", n, " points"));
  if (!(gradient > 0.0) || !std::isfinite(gradient))
    return absl::InvalidArgumentError(absl::StrCat("march_sizes: gradient ", gradient, " (must be > 0)"));
  for (std::size_t v = 0; v < n; ++v)
    if (!(h[v] > 0.0) || !std::isfinite(h[v]))
      return absl::InvalidArgumentError(absl::StrCat("march_sizes: size ", h[v], " at point ", v));
  if (scale != nullptr) {
    if (scale->size() != n)
      return absl::InvalidArgumentError(absl::StrCat("march_sizes: ", scale->size(), " scales for ", n, " points"));
    for (std::size_t v = 0; v < n; ++v)
      if (!((*scale)[v] > 0.0) || !std::isfinite((*scale)[v]))
        return absl::InvalidArgumentError(absl::StrCat("march_sizes: scale ", (*scale)[v], " at point ", v));
  }
  // The gradient per plane length along an edge or across a triangle.
  const auto step_gradient = [&](std::initializer_list<int> vertices) {
    if (scale == nullptr) return gradient;
    double sum = 0;
    for (int v : vertices) sum += (*scale)[v];
    return gradient * sum / static_cast<double>(vertices.size());
  };
  std::vector<int> start, items;
  vertex_triangles(mesh, &start, &items);
  if (cancel != nullptr) BICAMERAL_RETURN_IF_ERROR(cancel->check());
  using Entry = std::pair<double, int>;
  // Built at once from all nodes (O(n)) rather than by n pushes.
  std::vector<Entry> initial(n);
  for (std::size_t v = 0; v < n; ++v) initial[v] = {h[v], static_cast<int>(v)};
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap(std::greater<Entry>(), std::move(initial));
  std::vector<char> done(n, 0);
  const auto relax = [&](int w, double cand) {
    if (cand < h[w]) h[w] = cand, heap.emplace(cand, w);
  };
  // Each push lowers some h[w] after a pop of a smaller one; every vertex is
  // popped as final once, so the pops are bounded by n + pushes (finite).
  for (std::size_t pops = 0; !heap.empty(); ++pops) {
    if ((pops & 4095) == 4095 && cancel != nullptr) {
      absl::Status st = cancel->check();
      if (!st.ok()) return st;
    }
    const auto [hv, v] = heap.top();
    heap.pop();
    if (done[v] || hv > h[v]) continue;
    done[v] = 1;
    const Vec2& pv = mesh.points[v];
    for (int k = start[v]; k < start[v + 1]; ++k) {
      const auto& t = mesh.triangles[items[k]];
      const int i = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
      const int b = t[(i + 1) % 3], c = t[(i + 2) % 3];
      for (auto [w, u] : {std::pair<int, int>{b, c}, std::pair<int, int>{c, b}}) {
        if (done[w]) continue;
        relax(w, hv + step_gradient({v, w}) * (mesh.points[w] - pv).norm());
        if (done[u]) relax(w, hopf_lax(pv, hv, mesh.points[u], h[u], mesh.points[w], step_gradient({v, u, w})));
      }
    }
  }
  return absl::OkStatus();
}

}  // namespace bicameral
