// File: face_pieces.cpp
// Recursive bisection of a face into pieces along chords (see face_pieces.h).
#include "core/pipeline/face_pieces.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/geom/predicates.h"
#include "core/mesh/status_macros.h"
#include "core/pipeline/face_piece_geometry.h"
#include "core/sizing/place_nodes.h"

namespace bicameral {
namespace {

// Cells a side of the density grid (over the face's bounding box).
constexpr int kGridCells = 128;
// The first estimate, and how far under the piece bound it must be to keep
// the face whole without the finer one (it can miss small fine regions).
constexpr int kCoarseGridCells = 16;
constexpr double kCoarseMargin = 0.5;
// Candidate lines on each side of the balanced one, a 1/kStepsAcross of the
// part's extent apart (so up to 3/8 of it away).
constexpr int kCandidatesPerSide = 24;
constexpr double kStepsAcross = 64;

// A piece while the face is being cut: loops over merged point indices.
struct Part {
  std::vector<int> outer;               // counter-clockwise
  std::vector<std::vector<int>> holes;  // clockwise
  std::vector<int> embedded;            // indices into FaceLoops::embedded_source
  std::vector<int> chambers;            // indices into the face's chambers
};

class Splitter {
 public:
  Splitter(const FaceLoops& loops, const std::vector<LocalChamber>& chambers, const SizeField2& size, double cap,
           double gradient, const CancelToken* cancel)
      : loops_(loops), chambers_(chambers), size_(size), cap_(cap), gradient_(gradient), cancel_(cancel) {
    points_.assign(loops.domain.points.begin(), loops.domain.points.begin() + loops.boundary_nodes);
    spacing_.assign(points_.size(), 0.0);
    std::vector<int> count(points_.size(), 0);
    for (const auto& loop : loops.domain.loops)
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const int a = loop[i], b = loop[(i + 1) % loop.size()];
        const double len = (points_[a] - points_[b]).norm();
        spacing_[a] += len, spacing_[b] += len, ++count[a], ++count[b];
      }
    for (std::size_t v = 0; v < points_.size(); ++v) spacing_[v] = count[v] > 0 ? spacing_[v] / count[v] : cap;
  }

  // The pieces (leaves of the bisection, in depth-first order).
  absl::StatusOr<std::vector<Part>> run(const SplitOptions& options) {
    Part face;
    face.outer = loops_.domain.loops[0];
    face.holes.assign(loops_.domain.loops.begin() + 1, loops_.domain.loops.end());
    for (std::size_t k = 0; k < loops_.embedded_source.size(); ++k) face.embedded.push_back(static_cast<int>(k));
    for (std::size_t c = 0; c < chambers_.size(); ++c) face.chambers.push_back(static_cast<int>(c));
    // A coarse estimate first: most faces are far below one piece.
    grid_ = density_grid(points_, loops_.domain.loops, size_, kCoarseGridCells);
    if (part_profile(grid_, points_, loops_.domain.loops).total <= kCoarseMargin * options.max_piece_elements)
      return std::vector<Part>{std::move(face)};
    grid_ = density_grid(points_, loops_.domain.loops, size_, kGridCells);
    std::vector<Part> leaves;
    split(std::move(face), options, 0, leaves);
    if (!status_.ok()) return status_;
    return leaves;
  }

  const std::vector<Vec2>& points() const { return points_; }

 private:
  void split(Part part, const SplitOptions& options, int depth, std::vector<Part>& leaves) {
    if (!status_.ok() || (cancel_ != nullptr && !(status_ = cancel_->check()).ok())) return;
    std::vector<std::vector<int>> loops = {part.outer};
    loops.insert(loops.end(), part.holes.begin(), part.holes.end());
    // k pieces are due: the cut leaves floor(k / 2) of them on one side.
    const double total = part_profile(grid_, points_, loops).total;
    const int k = static_cast<int>(std::min(1e6, std::ceil(total / options.max_piece_elements)));
    if (depth >= options.max_depth || k <= 1) {
      leaves.push_back(std::move(part));
      return;
    }
    std::optional<std::vector<Part>> halves = bisect(part, loops, static_cast<double>(k / 2) / k);
    if (!halves) {
      leaves.push_back(std::move(part));
      return;
    }
    for (Part& half : *halves) split(std::move(half), options, depth + 1, leaves);
  }

  // The first line near the balanced one whose chords all pass, and the
  // parts it cuts `part` into: across the part's longer side first, then
  // across the other.
  std::optional<std::vector<Part>> bisect(const Part& part, const std::vector<std::vector<int>>& loops,
                                          double fraction) {
    const Profile first = part_profile(grid_, points_, loops, fraction);
    for (int axis : {first.axis, 1 - first.axis}) {
      const Profile profile = axis == first.axis ? first : part_profile(grid_, points_, loops, fraction, axis);
      const double step = (profile.hi - profile.lo) / kStepsAcross;
      for (int k = 0; k <= 2 * kCandidatesPerSide; ++k) {
        const int m = (k + 1) / 2 * (k % 2 == 1 ? 1 : -1);
        const double c = profile.balanced + m * step;
        if (!(c > profile.lo && c < profile.hi)) continue;
        if (cancel_ != nullptr && !(status_ = cancel_->check()).ok()) return std::nullopt;
        std::optional<std::vector<Chord>> chords = line_chords(part, axis, c);
        if (!chords) continue;
        const std::size_t first_new = points_.size();
        if (discretize(*chords)) {
          std::optional<std::vector<Part>> parts = cut(part, *chords);
          if (parts) return parts;
        }
        points_.resize(first_new), spacing_.resize(first_new);
        if (!status_.ok()) return std::nullopt;
      }
    }
    return std::nullopt;
  }

  // The chords of line {p : p[axis] = c} across the part, or none if the
  // line meets a hole or a loop node, or a chord fails chord_ok().
  std::optional<std::vector<Chord>> line_chords(const Part& part, int axis, double c) const {
    const double extent = std::max(grid_.cell * kGridCells, 1e-300);
    for (const auto* loop : loop_list(part))
      for (int v : *loop)
        if (std::abs(points_[v][axis] - c) <= 1e-9 * extent) return std::nullopt;
    for (const auto& hole : part.holes)
      if (!line_crossings(points_, hole, axis, c).empty()) return std::nullopt;
    const std::vector<Crossing> x = line_crossings(points_, part.outer, axis, c);
    if (x.empty() || x.size() % 2 != 0) return std::nullopt;
    std::vector<Chord> chords;
    std::vector<char> used(part.outer.size(), 0);
    for (std::size_t i = 0; i + 1 < x.size(); i += 2) {
      Chord chord;
      chord.a_pos = snapped(part.outer, x[i], axis, c);
      chord.b_pos = snapped(part.outer, x[i + 1], axis, c);
      // The interior lies left of the outer loop: walk the chord from the
      // crossing where the loop runs one way to the one where it runs back.
      if (used[chord.a_pos] || used[chord.b_pos]) return std::nullopt;
      used[chord.a_pos] = used[chord.b_pos] = 1;
      chord.a = part.outer[chord.a_pos], chord.b = part.outer[chord.b_pos];
      if (!chord_ok(part, chord)) return std::nullopt;
      chords.push_back(chord);
    }
    return chords;
  }

  bool chord_ok(const Part& part, const Chord& chord) const {
    const int n = static_cast<int>(part.outer.size());
    const int da = std::abs(chord.a_pos - chord.b_pos);
    if (chord.a == chord.b || da == 1 || da == n - 1) return false;
    const Vec2 &a = points_[chord.a], &b = points_[chord.b];
    const double length = (b - a).norm();
    if (!(length >= 2 * std::min(spacing_[chord.a], spacing_[chord.b]))) return false;
    if (!meets_boundary_well(points_, part.outer, chord.a_pos, b) ||
        !meets_boundary_well(points_, part.outer, chord.b_pos, a))
      return false;
    for (const auto* loop : loop_list(part)) {
      const int m = static_cast<int>(loop->size());
      for (int i = 0; i < m; ++i) {
        const int p = (*loop)[i], q = (*loop)[(i + 1) % m];
        if (p != chord.a && p != chord.b && q != chord.a && q != chord.b &&
            segments_meet(a, b, points_[p], points_[q]))
          return false;
        // Clear of the other loop nodes (the endpoints' loop neighbours are
        // the angle test's).
        const bool beside =
            (loop == &part.outer) && (near_on_loop(i, chord.a_pos, m) || near_on_loop(i, chord.b_pos, m));
        if (p != chord.a && p != chord.b && !beside &&
            point_segment_distance(points_[p], a, b) < kLoopClearance * spacing_[p])
          return false;
      }
    }
    for (int c : part.chambers) {
      const LocalChamber& ch = chambers_[c];
      const double margin = ch.radius + std::max(0.5 * ch.radius, 4 * size_.size_at(ch.source));
      if (point_segment_distance(ch.source, a, b) < margin) return false;
    }
    for (int k : part.embedded) {
      const Vec2& p = loops_.domain.points[loops_.boundary_nodes + k];
      if (point_segment_distance(p, a, b) < 2 * size_.size_at(p)) return false;
    }
    return true;
  }

  // Nodes on every chord, from the request's field capped by the H-shock
  // rise from the spacing of the loop nodes that can matter (appended to
  // points_ and spacing_; false if placing failed).
  bool discretize(std::vector<Chord>& chords) {
    for (Chord& chord : chords) {
      if (cancel_ != nullptr && !(status_ = cancel_->check()).ok()) return false;
      const Vec2 a = points_[chord.a], b = points_[chord.b];
      const double length = (b - a).norm();
      std::vector<int> near;
      for (std::size_t v = 0; v < spacing_.size(); ++v)
        if (spacing_[v] + gradient_ * point_segment_distance(points_[v], a, b) < cap_)
          near.push_back(static_cast<int>(v));
      auto h = [&](double s) {
        const Vec2 p = a + (s / length) * (b - a);
        double value = std::min(cap_, size_.size_at(p));
        for (int v : near) value = std::min(value, spacing_[v] + gradient_ * (p - points_[v]).norm());
        return value;
      };
      NodePlacementOptions options;
      options.cancel = cancel_;
      auto at = place_nodes(length, h, options);
      if (!at.ok()) {
        if (absl::IsCancelled(at.status()) || absl::IsDeadlineExceeded(at.status())) status_ = at.status();
        return false;
      }
      const std::vector<double>& s = *at;
      chord.interior.clear();
      for (std::size_t k = 1; k + 1 < s.size(); ++k) {
        chord.interior.push_back(static_cast<int>(points_.size()));
        points_.push_back(a + (s[k] / length) * (b - a));
        spacing_.push_back(0.5 * (s[k + 1] - s[k - 1]));
      }
    }
    return true;
  }

  // The parts the chords cut `part` into: the outer loop is walked forward,
  // across a chord at each of its ends; holes, embedded points and chambers
  // go to the part that holds them. None if one is held by no part.
  std::optional<std::vector<Part>> cut(const Part& part, const std::vector<Chord>& chords) const {
    std::vector<std::vector<int>> outers = walk_cut_loops(part.outer, chords);
    std::vector<Part> parts(outers.size());
    for (std::size_t i = 0; i < outers.size(); ++i) {
      if (outers[i].size() < 3) return std::nullopt;
      parts[i].outer = std::move(outers[i]);
    }
    auto holder = [&](const Vec2& q) -> int {
      for (std::size_t i = 0; i < parts.size(); ++i)
        if (inside_loop(points_, parts[i].outer, q)) return static_cast<int>(i);
      return -1;
    };
    for (const auto& hole : part.holes) {
      const int i = holder(points_[hole[0]]);
      if (i < 0) return std::nullopt;
      parts[i].holes.push_back(hole);
    }
    for (int k : part.embedded) {
      const int i = holder(loops_.domain.points[loops_.boundary_nodes + k]);
      if (i < 0) return std::nullopt;
      parts[i].embedded.push_back(k);
    }
    for (int c : part.chambers) {
      const LocalChamber& ch = chambers_[c];
      int i = -1;
      if (ch.source_point >= 0) {
        for (std::size_t j = 0; j < parts.size() && i < 0; ++j)
          for (const auto* loop : loop_list(parts[j]))
            if (std::find(loop->begin(), loop->end(), ch.source_point) != loop->end()) i = static_cast<int>(j);
      } else {
        i = holder(ch.source);
      }
      if (i < 0) return std::nullopt;
      parts[i].chambers.push_back(c);
    }
    return parts;
  }

  static std::vector<const std::vector<int>*> loop_list(const Part& part) {
    std::vector<const std::vector<int>*> out = {&part.outer};
    for (const auto& h : part.holes) out.push_back(&h);
    return out;
  }

  // The loop node of the crossed segment nearer the line.
  int snapped(const std::vector<int>& loop, const Crossing& x, int axis, double c) const {
    const int n = static_cast<int>(loop.size());
    const int next = (x.segment + 1) % n;
    const double dp = std::abs(points_[loop[x.segment]][axis] - c), dq = std::abs(points_[loop[next]][axis] - c);
    return dp <= dq ? x.segment : next;
  }

  static bool near_on_loop(int i, int pos, int m) {
    const int d = std::abs(i - pos);
    return d <= 1 || d == m - 1;
  }

  static constexpr double kLoopClearance = 0.7;

  const FaceLoops& loops_;
  const std::vector<LocalChamber>& chambers_;
  const SizeField2& size_;
  const double cap_, gradient_;
  const CancelToken* cancel_;
  absl::Status status_;          // the cancel token's, once it stopped the cutting
  std::vector<Vec2> points_;     // the face's loop nodes, then the chord nodes
  std::vector<double> spacing_;  // the loop spacing at each of points_
  DensityGrid grid_;
};

// A part as a piece: its points (loop nodes in loop order, then its embedded
// points), loops over them, its chambers with their nodes renumbered.
FacePieces::Piece to_piece(const Part& part, const std::vector<Vec2>& points, const FaceLoops& face,
                           const std::vector<LocalChamber>& chambers) {
  FacePieces::Piece piece;
  std::vector<int> local_of;  // merged index -> piece index (sparse use)
  auto local = [&](int v) {
    if (static_cast<int>(local_of.size()) <= v) local_of.resize(v + 1, -1);
    if (local_of[v] < 0) {
      local_of[v] = static_cast<int>(piece.merged.size());
      piece.merged.push_back(v);
      piece.loops.domain.points.push_back(points[v]);
    }
    return local_of[v];
  };
  std::vector<const std::vector<int>*> loops = {&part.outer};
  for (const auto& h : part.holes) loops.push_back(&h);
  for (const auto* loop : loops) {
    std::vector<int> l;
    for (int v : *loop) l.push_back(local(v));
    piece.loops.domain.loops.push_back(std::move(l));
  }
  piece.loops.boundary_nodes = piece.merged.size();
  for (int k : part.embedded) {
    piece.loops.embedded_source.push_back(face.embedded_source[k]);
    piece.loops.domain.points.push_back(face.domain.points[face.boundary_nodes + k]);
  }
  auto renumber = [&](int v) { return v >= 0 && v < static_cast<int>(local_of.size()) ? local_of[v] : -1; };
  for (int c : part.chambers) {
    LocalChamber ch = chambers[c];
    if (ch.source_point >= 0) ch.source_point = renumber(ch.source_point);
    for (int& v : ch.side_a) v = renumber(v);
    for (int& v : ch.side_b) v = renumber(v);
    piece.chamber_index.push_back(c);
    piece.chambers.push_back(std::move(ch));
  }
  return piece;
}

}  // namespace

absl::StatusOr<FacePieces> split_face(const FaceLoops& loops, const std::vector<LocalChamber>& chambers,
                                      const SizeField2& size, double cap, double gradient,
                                      const SplitOptions& options, const CancelToken* cancel) {
  FacePieces out;
  if (!(options.max_piece_elements > 0) || loops.domain.loops.empty()) return out;
  Splitter splitter(loops, chambers, size, cap, gradient, cancel);
  BICAMERAL_ASSIGN_OR_RETURN(const std::vector<Part> parts, splitter.run(options));
  if (parts.size() < 2) return out;
  const std::vector<Vec2>& points = splitter.points();
  out.chord_points.assign(points.begin() + loops.boundary_nodes, points.end());
  for (const Part& part : parts) {
    FacePieces::Piece piece = to_piece(part, points, loops, chambers);
    for (const LocalChamber& ch : piece.chambers) {
      bool whole = ch.source_point >= 0 || ch.kind == SourceKind::kFacePoint;
      for (int v : ch.side_a) whole = whole && v >= 0;
      for (int v : ch.side_b) whole = whole && v >= 0;
      if (!whole || (ch.kind != SourceKind::kFacePoint && ch.source_point < 0)) return FacePieces();
    }
    out.pieces.push_back(std::move(piece));
  }
  return out;
}

}  // namespace bicameral
