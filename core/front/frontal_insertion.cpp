// File: frontal_insertion.cpp
// The frontal-Delaunay refinement loop (see frontal_insertion.h). A max-heap
// of active triangles keyed by normalised circumradius, with lazy deletion:
// an entry is stale when its slot's generation changed since the push.
#include "core/geom/circumcenter.h"
#include "core/front/frontal_insertion.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "absl/strings/str_cat.h"
#include "core/mesh/status_macros.h"

namespace bicameral {
namespace {

inline int nxt(int i) { return i == 2 ? 0 : i + 1; }
inline int prv(int i) { return i == 0 ? 2 : i - 1; }

constexpr double kSqrt3Half = 0.86602540378443864676;
// No new point lower over a boundary segment than this share of its length
// (its triangle there would have angles under about 11 degrees at the
// segment's ends): a quad face's coarse front put one 0.11 over a segment
// 14.8 long (a 0.8-degree triangle, quads of 1 degree after the split).
constexpr double kMinHeightOverSegments = 0.1;

// Triangles created or removed between two cancel polls, at most (plus one
// step's worth).
constexpr std::size_t kPollWork = 4096;

enum State : std::uint8_t { kBad = 0, kAccepted = 1 };

struct HeapEntry {
  double key;
  int tri;
  std::uint32_t gen;
  bool operator<(const HeapEntry& o) const { return key < o.key; }
};


class FrontalRefiner {
 public:
  FrontalRefiner(Triangulation* tri, std::vector<double>* vsize, const SizeField2& size, const FrontalOptions& opt)
      : tri_(*tri), vsize_(*vsize), size_(size), opt_(opt) {}

  absl::Status run(const CancelToken* cancel, FrontalStats* stats);

 private:
  void grow_slots();
  void classify(int t);
  bool sharp_ear(int t) const;
  bool is_active(int t) const;
  void push(int t);
  void push_if_active(int t);
  void accept(int t);  // abandon: accept without a point, activate neighbours
  bool new_point(int t, Vec2* p) const;
  void right_angled_point(const Vec2& pa, const Vec2& pb, const Vec2& nrm, double h, const Vec2& cc, Vec2* p) const;
  absl::Status step(const HeapEntry& e);

  Triangulation& tri_;
  std::vector<double>& vsize_;
  const SizeField2& size_;
  const FrontalOptions& opt_;
  const double ear_angle_rad_ = opt_.ear_angle_deg * 3.14159265358979323846 / 180.0;
  std::vector<std::uint8_t> state_;
  std::vector<double> ratio_;
  std::vector<std::uint32_t> queued_;  // generation + 1 while in the heap
  std::vector<HeapEntry> heap_;
  FrontalStats stats_;
  // Work since the last cancel poll, in triangles touched: early cavities
  // (points inserted into the boundary's long slivers) hold thousands of
  // triangles each, so a poll every N steps alone would be far too rare.
  std::size_t work_ = 0;
};

void FrontalRefiner::grow_slots() {
  const std::size_t n = static_cast<std::size_t>(tri_.num_slots());
  if (state_.size() >= n) return;
  state_.resize(n, kBad);
  ratio_.resize(n, 0.0);
  queued_.resize(n, 0);
}

void FrontalRefiner::classify(int t) {
  const Triangulation::Tri& tr = tri_.tri(t);
  const Vec2& a = tri_.point(tr.v[0]);
  const Vec2& b = tri_.point(tr.v[1]);
  const Vec2& c = tri_.point(tr.v[2]);
  Vec2 cc;
  double r = circumcenter(a, b, c, &cc) ? (cc - a).norm() : INFINITY;
  const double h = (vsize_[tr.v[0]] + vsize_[tr.v[1]] + vsize_[tr.v[2]]) / 3.0;
  ratio_[t] = r / h;
  state_[t] = ratio_[t] < opt_.accept_ratio || sharp_ear(t) ? kAccepted : kBad;
}

// Two constrained edges of t (opposite v[k+1] and v[k+2]) meet at v[k] at
// less than the ear angle.
bool FrontalRefiner::sharp_ear(int t) const {
  for (int k = 0; k < 3; ++k) {
    if (!tri_.constrained(t, nxt(k)) || !tri_.constrained(t, prv(k))) continue;
    const Triangulation::Tri& tr = tri_.tri(t);
    const Vec2 u = tri_.point(tr.v[nxt(k)]) - tri_.point(tr.v[k]), v = tri_.point(tr.v[prv(k)]) - tri_.point(tr.v[k]);
    if (std::atan2(std::fabs(u.x() * v.y() - u.y() * v.x()), u.dot(v)) < ear_angle_rad_) return true;
  }
  return false;
}

// Bad, with an edge on the boundary or next to an accepted triangle.
bool FrontalRefiner::is_active(int t) const {
  if (state_[t] != kBad) return false;
  const Triangulation::Tri& tr = tri_.tri(t);
  for (int i = 0; i < 3; ++i) {
    const int u = tr.n[i];
    if (u < 0 || state_[u] == kAccepted) return true;
  }
  return false;
}

void FrontalRefiner::push(int t) {
  const std::uint32_t g = tri_.generation(t);
  if (queued_[t] == g + 1) return;
  queued_[t] = g + 1;
  heap_.push_back({ratio_[t], t, g});
  std::push_heap(heap_.begin(), heap_.end());
}

void FrontalRefiner::push_if_active(int t) {
  if (is_active(t)) push(t);
}

void FrontalRefiner::accept(int t) {
  state_[t] = kAccepted;
  ++stats_.abandoned;
  for (int i = 0; i < 3; ++i) {
    const int u = tri_.neighbor(t, i);
    if (u >= 0) push_if_active(u);
  }
}

// The frontal point for active triangle t: on the perpendicular bisector of
// a front edge, inside t's side, at sqrt(3)/2 of the edge's local size but
// no farther than t's circumcentre (so the point lies in t's circumcircle
// and t is part of its cavity).
bool FrontalRefiner::new_point(int t, Vec2* p) const {
  const Triangulation::Tri& tr = tri_.tri(t);
  Vec2 cc;
  if (!circumcenter(tri_.point(tr.v[0]), tri_.point(tr.v[1]), tri_.point(tr.v[2]), &cc)) return false;
  double best_q = 0.0;
  for (int i = 0; i < 3; ++i) {
    const int u = tr.n[i];
    if (!(u < 0 || state_[u] == kAccepted)) continue;
    const int a = tr.v[nxt(i)], b = tr.v[prv(i)];
    const Vec2& pa = tri_.point(a);
    const Vec2& pb = tri_.point(b);
    const Vec2 ab = pb - pa;
    const double len = ab.norm();
    if (!(len > 0.0)) continue;
    const Vec2 nrm(-ab.y() / len, ab.x() / len);  // points into t
    const Vec2 mid = 0.5 * (pa + pb);
    const double q = (cc - mid).dot(nrm);
    if (q <= best_q) continue;  // circumcentre behind (or on) this edge
    best_q = q;
    double h = 0.5 * (vsize_[a] + vsize_[b]);
    // In a graded field the size at the edge is not the size where the
    // point lands: average it with the size there.
    const double h2 = size_.size_at(mid + kSqrt3Half * h * nrm);
    if (h2 > 0.0 && std::isfinite(h2)) h = 0.5 * (h + h2);
    const double d = std::min(kSqrt3Half * h, q);
    *p = mid + d * nrm;
    if (opt_.cross != nullptr) right_angled_point(pa, pb, nrm, h, cc, p);
  }
  return best_q > 0.0;
}

// The right-angled point on front edge (pa, pb), nrm pointing into the
// triangle whose circumcentre is cc: the edge runs mostly along one axis of
// the cross at its midpoint, the new leg rises along the other axis (into
// the triangle) from the endpoint lower along it, h long, so that the
// triangle is right isosceles when the edge is on size and aligned, and
// completes the square when the edge is the diagonal of a square of side
// h. The leg is
// shortened to stay inside the circumcircle (so the triangle is in the
// point's cavity); where that leaves under half of h, *p keeps the
// equilateral point.
void FrontalRefiner::right_angled_point(const Vec2& pa, const Vec2& pb, const Vec2& nrm, double h, const Vec2& cc,
                                        Vec2* p) const {
  const Vec2 u = opt_.cross->axis_at(0.5 * (pa + pb));
  const Vec2 v(-u.y(), u.x());
  const Vec2 ab = pb - pa;
  Vec2 leg = std::fabs(ab.dot(u)) >= std::fabs(ab.dot(v)) ? v : u;
  if (leg.dot(nrm) < 0) leg = -leg;
  const Vec2& foot = pa.dot(leg) <= pb.dot(leg) ? pa : pb;
  // The ray foot + t leg leaves the circumcircle (through foot) at t = 2 (cc - foot) . leg.
  const double exit = 2.0 * (cc - foot).dot(leg);
  const double d = std::min(h, 0.9 * exit);
  if (d >= 0.5 * h) *p = foot + d * leg;
}

absl::Status FrontalRefiner::step(const HeapEntry& e) {
  const int t = e.tri;
  Vec2 p;
  if (!new_point(t, &p)) {
    accept(t);
    return absl::OkStatus();
  }
  const Triangulation::Location loc = tri_.locate(p, t, 4096);
  if (loc.kind != Triangulation::LocateKind::kInside) {
    accept(t);
    return absl::OkStatus();
  }
  const double h = size_.size_at(p);
  if (!(h > 0.0) || !std::isfinite(h))
    return absl::InvalidArgumentError(absl::StrCat("the size field returned ", h, " at (", p.x(), ", ", p.y(), ")"));
  const int v = tri_.add_vertex(p);
  // A point that would make a sliver on a boundary segment (the segment
  // stays) is not inserted: the triangle is accepted as it is.
  const bool inserted = tri_.insert_vertex(v, loc.tri, 0.0, kMinHeightOverSegments);
  work_ += tri_.cavity().size();  // also filled when the insertion is refused
  if (!inserted) {
    tri_.pop_vertex();
    accept(t);
    return absl::OkStatus();
  }
  vsize_.resize(tri_.num_vertices());
  vsize_[v] = h;
  ++stats_.inserted;
  grow_slots();
  const std::vector<int>& created = tri_.created();
  for (int c : created) {
    classify(c);
    queued_[c] = 0;
  }
  for (int c : created) {
    if (state_[c] == kBad) {
      push_if_active(c);
    } else {
      for (int i = 0; i < 3; ++i) {
        const int u = tri_.neighbor(c, i);
        if (u >= 0) push_if_active(u);
      }
    }
  }
  // t survived (the point fell outside its visible cavity): accept it so
  // that the loop always progresses.
  if (tri_.alive(t) && tri_.generation(t) == e.gen) accept(t);
  return absl::OkStatus();
}

absl::Status FrontalRefiner::run(const CancelToken* cancel, FrontalStats* stats) {
  grow_slots();
  for (int t = 0; t < tri_.num_slots(); ++t) {
    if ((t & 16383) == 16383 && cancel != nullptr) BICAMERAL_RETURN_IF_ERROR(cancel->check());
    if (tri_.alive(t)) classify(t);
  }
  for (int t = 0; t < tri_.num_slots(); ++t)
    if (tri_.alive(t)) push_if_active(t);
  // Each step either inserts a point (bounded by max_vertices) or accepts a
  // triangle; the iteration bound backs this argument up.
  const std::size_t bound = 64 * opt_.max_vertices + (std::size_t{1} << 22);
  absl::Status st;
  int counted = tri_.num_vertices();  // inserted points already added to the token's progress
  for (std::size_t it = 0; !heap_.empty(); ++it) {
    if (it > bound) return absl::InternalError("frontal refinement exceeded its step bound");
    // Poll every 256 steps, or sooner after big cavities: about 20 us of
    // work between polls at most, so a cancel stops the run in well under 10 ms.
    if (cancel != nullptr && ((it & 255) == 0 || work_ >= kPollWork)) {
      work_ = 0;
      cancel->add_progress(static_cast<std::uint64_t>(tri_.num_vertices() - counted));
      counted = tri_.num_vertices();
      st = cancel->check();
      if (!st.ok()) return st;
    }
    std::pop_heap(heap_.begin(), heap_.end());
    const HeapEntry e = heap_.back();
    heap_.pop_back();
    const int t = e.tri;
    if (!tri_.alive(t) || tri_.generation(t) != e.gen) continue;
    queued_[t] = 0;
    if (!is_active(t)) continue;
    if (static_cast<std::size_t>(tri_.num_vertices()) >= opt_.max_vertices)
      return absl::ResourceExhaustedError(
          absl::StrCat("the mesh needs more than ", opt_.max_vertices, " points (FrontOptions::max_points)"));
    st = step(e);
    if (!st.ok()) return st;
  }
  if (cancel != nullptr) cancel->add_progress(static_cast<std::uint64_t>(tri_.num_vertices() - counted));
  if (stats) *stats = stats_;
  return absl::OkStatus();
}

}  // namespace

absl::Status refine_frontal(Triangulation* tri, std::vector<double>* vertex_size, const SizeField2& size,
                            const FrontalOptions& options, const CancelToken* cancel, FrontalStats* stats) {
  vertex_size->resize(tri->num_vertices(), 0.0);
  FrontalRefiner refiner(tri, vertex_size, size, options);
  return refiner.run(cancel, stats);
}

}  // namespace bicameral
