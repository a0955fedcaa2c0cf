// File: test_surfaces.h
// Curved test surfaces built in code, tessellated as rings of nodes zipped
// into near-equilateral triangles: cylinders (full, split, capped),
// spherical caps, a closed sphere, and planar squares for reference.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "core/mesh/surface.h"
#include "core/topology/topology.h"

namespace bicameral::test {

// Every triangle of s as one face (the tests' surfaces are one face each).
inline TopoFace whole_face(const Surface& s, int id = 1) {
  TopoFace f;
  f.id = id;
  for (int t = 0; t < static_cast<int>(s.triangles.size()); ++t) f.triangles.push_back(t);
  return f;
}

// A closed ring of nodes by angle about the z axis (one node: a pole).
struct Ring {
  std::vector<int> nodes;
  std::vector<double> angles;  // increasing, in [a0, a0 + 2π)
};

inline Ring add_ring(Surface& s, int count, double angle0, const std::function<Vec3(double)>& at) {
  Ring r;
  for (int i = 0; i < count; ++i) {
    const double a = angle0 + 2 * M_PI * i / count;
    r.nodes.push_back(static_cast<int>(s.nodes.size()));
    r.angles.push_back(a);
    s.nodes.push_back(at(a));
  }
  return r;
}

// Triangles between two rings, advancing on whichever ring's next node comes
// first in angle (a pole ring gives a fan). Orientation is fixed afterwards.
inline void zip_rings(const Ring& a, const Ring& b, int face_id, Surface& s) {
  auto push = [&](int p, int q, int r) {
    s.triangles.push_back({p, q, r});
    s.face_ids.push_back(face_id);
  };
  const int na = static_cast<int>(a.nodes.size()), nb = static_cast<int>(b.nodes.size());
  if (na == 1 || nb == 1) {
    const Ring& ring = na == 1 ? b : a;
    const int pole = na == 1 ? a.nodes[0] : b.nodes[0];
    for (std::size_t i = 0; i < ring.nodes.size(); ++i) push(ring.nodes[i], ring.nodes[(i + 1) % ring.nodes.size()], pole);
    return;
  }
  // Start b at its node nearest in angle to a's first node.
  int j0 = 0;
  for (int j = 0; j < nb; ++j)
    if (std::abs(std::remainder(b.angles[j] - a.angles[0], 2 * M_PI)) <
        std::abs(std::remainder(b.angles[j0] - a.angles[0], 2 * M_PI)))
      j0 = j;
  // b's angles unwrapped from its start, which lies nearest to a's first.
  std::vector<double> unwrapped_b(nb + 1);
  unwrapped_b[0] = a.angles[0] + std::remainder(b.angles[j0] - a.angles[0], 2 * M_PI);
  for (int j = 1; j <= nb; ++j) {
    double d = j == nb ? 2 * M_PI : b.angles[(j0 + j) % nb] - b.angles[j0];
    if (d < 0) d += 2 * M_PI;
    unwrapped_b[j] = unwrapped_b[0] + d;
  }
  auto angle_a = [&](int i) { return a.angles[i % na] + 2 * M_PI * (i / na); };
  int i = 0, j = 0;
  for (int step = 0; step < na + nb; ++step) {
    const bool advance_a = j == nb || (i < na && angle_a(i + 1) <= unwrapped_b[j + 1]);
    const int ai = a.nodes[i % na], bj = b.nodes[(j0 + j) % nb];
    if (advance_a) {
      push(ai, a.nodes[(i + 1) % na], bj);
      ++i;
    } else {
      push(ai, b.nodes[(j0 + j + 1) % nb], bj);
      ++j;
    }
  }
}

// Makes every triangle's normal agree with `outward` at its centroid.
inline void orient(Surface& s, const std::function<Vec3(const Vec3&)>& outward, std::size_t from = 0) {
  for (std::size_t t = from; t < s.triangles.size(); ++t) {
    auto& tri = s.triangles[t];
    const Vec3 &a = s.nodes[tri[0]], &b = s.nodes[tri[1]], &c = s.nodes[tri[2]];
    if ((b - a).cross(c - a).dot(outward((a + b + c) / 3.0)) < 0) std::swap(tri[1], tri[2]);
  }
}

inline int ring_count(double circumference, double edge) { return std::max(6, static_cast<int>(std::lround(circumference / edge))); }

// Rings of the lateral surface of a cylinder about z (radius r, z from 0 to
// h), edge about `edge`; staggered rings give near-equilateral triangles,
// aligned ones a grid whose columns can split the cylinder into faces.
inline std::vector<Ring> cylinder_rings(Surface& s, double r, double h, double edge, bool staggered) {
  const int n = ring_count(2 * M_PI * r, edge);
  const int rows = std::max(1, static_cast<int>(std::lround(h / (edge * std::sqrt(3.0) / 2))));
  std::vector<Ring> rings;
  for (int k = 0; k <= rows; ++k) {
    const double z = h * k / rows;
    const double a0 = staggered && k % 2 ? M_PI / n : 0.0;
    rings.push_back(add_ring(s, n, a0, [&](double a) { return Vec3(r * std::cos(a), r * std::sin(a), z); }));
  }
  return rings;
}

// The open lateral surface of a cylinder. faces > 1 splits it by angle into
// that many faces (ids 1..faces) along grid columns (aligned rings).
inline Surface cylinder(double r, double h, double edge, int faces = 1) {
  Surface s;
  const std::vector<Ring> rings = cylinder_rings(s, r, h, edge, faces == 1);
  for (std::size_t k = 0; k + 1 < rings.size(); ++k) zip_rings(rings[k], rings[k + 1], 1, s);
  orient(s, [](const Vec3& p) { return Vec3(p.x(), p.y(), 0); });
  if (faces > 1)
    for (std::size_t t = 0; t < s.triangles.size(); ++t) {
      const auto& tri = s.triangles[t];
      const Vec3 c = (s.nodes[tri[0]] + s.nodes[tri[1]] + s.nodes[tri[2]]) / 3.0;
      const double a = std::atan2(c.y(), c.x()) + (c.y() < 0 ? 2 * M_PI : 0.0);
      const int n = static_cast<int>(rings[0].nodes.size());
      const int column = std::min(n - 1, static_cast<int>(a / (2 * M_PI) * n));  // whole grid columns per face
      s.face_ids[t] = 1 + column * faces / n;
    }
  return s;
}

// Fills the plane disc inside `outer` (a ring of radius r in z = const,
// already in s) with rings down to its centre, as face `face_id`, +z up.
inline void fill_disc(Surface& s, Ring outer, double r, double z, double edge, int face_id, double r_inner = 0) {
  const std::size_t from = s.triangles.size();
  const int rings = std::max(1, static_cast<int>(std::lround((r - r_inner) / (edge * std::sqrt(3.0) / 2))));
  for (int k = rings - 1; k >= 0; --k) {
    const double rk = r_inner + (r - r_inner) * k / rings;
    const int n = rk == 0 ? 1 : ring_count(2 * M_PI * rk, edge);
    Ring inner = add_ring(s, n, outer.angles[0] + (k % 2 ? M_PI / n : 0.0),
                          [&](double a) { return Vec3(rk * std::cos(a), rk * std::sin(a), z); });
    zip_rings(outer, inner, face_id, s);
    outer = inner;
  }
  orient(s, [](const Vec3&) { return Vec3(0, 0, 1); }, from);
}

// A cylinder (face 1) closed at its top by a flat disc (face 2): the rim is
// an edge the curved and the planar face share.
inline Surface capped_cylinder(double r, double h, double edge) {
  Surface s;
  std::vector<Ring> rings = cylinder_rings(s, r, h, edge, true);
  for (std::size_t k = 0; k + 1 < rings.size(); ++k) zip_rings(rings[k], rings[k + 1], 1, s);
  orient(s, [](const Vec3& p) { return Vec3(p.x(), p.y(), 0); });
  fill_disc(s, rings.back(), r, h, edge, 2);
  return s;
}

// Planar references: a disc of radius r, an annulus between r_inner and r.
inline Surface planar_disc(double r, double edge) {
  Surface s;
  const Ring outer = add_ring(s, ring_count(2 * M_PI * r, edge), 0.0, [&](double a) { return Vec3(r * std::cos(a), r * std::sin(a), 0); });
  fill_disc(s, outer, r, 0, edge, 1);
  return s;
}

inline Surface planar_annulus(double r_inner, double r, double edge) {
  Surface s;
  const Ring outer = add_ring(s, ring_count(2 * M_PI * r, edge), 0.0, [&](double a) { return Vec3(r * std::cos(a), r * std::sin(a), 0); });
  fill_disc(s, outer, r, 0, edge, 1, r_inner);
  return s;
}

// A zone of a sphere of radius r about the origin, between polar angles
// `polar_min` (0: from the north pole, a cap) and `polar_max` (π: down to
// the south pole; with polar_min 0 the whole sphere, closed).
inline Surface sphere_zone(double r, double polar_max, double edge, double polar_min = 0) {
  Surface s;
  const int rows = std::max(1, static_cast<int>(std::lround(r * (polar_max - polar_min) / (edge * std::sqrt(3.0) / 2))));
  std::vector<Ring> rings;
  for (int k = 0; k <= rows; ++k) {
    const double phi = polar_min + (polar_max - polar_min) * k / rows;
    const bool pole = (k == 0 && polar_min <= 0) || (k == rows && polar_max >= M_PI);
    const int n = pole ? 1 : ring_count(2 * M_PI * r * std::sin(phi), edge);
    rings.push_back(add_ring(s, n, k % 2 ? 0.3 : 0.0, [&](double a) {
      return pole ? Vec3(0, 0, k == 0 ? r : -r) : Vec3(r * std::sin(phi) * std::cos(a), r * std::sin(phi) * std::sin(a), r * std::cos(phi));
    }));
  }
  for (std::size_t k = 0; k + 1 < rings.size(); ++k) zip_rings(rings[k], rings[k + 1], 1, s);
  orient(s, [](const Vec3& p) { return p; });
  return s;
}

// A torus (tube radius b about a circle of radius a in z = 0): closed, genus 1.
inline Surface torus(double a, double b, int around, int tube) {
  Surface s;
  for (int i = 0; i < around; ++i)
    for (int j = 0; j < tube; ++j) {
      const double u = 2 * M_PI * i / around, v = 2 * M_PI * j / tube;
      s.nodes.push_back(Vec3((a + b * std::cos(v)) * std::cos(u), (a + b * std::cos(v)) * std::sin(u), b * std::sin(v)));
    }
  auto id = [&](int i, int j) { return (i % around) * tube + j % tube; };
  for (int i = 0; i < around; ++i)
    for (int j = 0; j < tube; ++j) {
      s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      s.face_ids.insert(s.face_ids.end(), {1, 1});
    }
  orient(s, [&](const Vec3& p) -> Vec3 { return p - a * Vec3(p.x(), p.y(), 0).normalized(); });
  return s;
}

// A bumpy, jittered grid over [0, n]² (z = a smooth bump), each cell split
// by a pseudo-random diagonal: a curved face with obtuse triangles, so
// some cotangent weights are negative.
inline Surface bumpy_grid(int n, double jitter, double bump) {
  Surface s;
  unsigned state = 12345u;
  auto next = [&] { state = state * 1664525u + 1013904223u; return (state >> 8) / double(1 << 24) - 0.5; };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool edge = i == 0 || j == 0 || i == n || j == n;
      const double x = i + (edge ? 0.0 : jitter * next()), y = j + (edge ? 0.0 : jitter * next());
      s.nodes.push_back(Vec3(x, y, bump * std::sin(M_PI * x / n) * std::sin(M_PI * y / n)));
    }
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (next() > 0) {
        s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      } else {
        s.triangles.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
        s.triangles.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      }
      s.face_ids.insert(s.face_ids.end(), {1, 1});
    }
  return s;
}

// Punches a hole: removes every triangle with a node within `radius` of
// `centre` (unused nodes stay; validation ignores them only if unused, so
// they are dropped and the rest renumbered).
inline Surface punch(const Surface& in, const Vec3& centre, double radius) {
  std::vector<char> gone(in.nodes.size(), 0);
  for (std::size_t n = 0; n < in.nodes.size(); ++n) gone[n] = (in.nodes[n] - centre).norm() < radius;
  Surface out;
  std::vector<int> index(in.nodes.size(), -1);
  for (std::size_t t = 0; t < in.triangles.size(); ++t) {
    const auto& tri = in.triangles[t];
    if (gone[tri[0]] || gone[tri[1]] || gone[tri[2]]) continue;
    std::array<int, 3> local;
    for (int k = 0; k < 3; ++k) {
      if (index[tri[k]] < 0) index[tri[k]] = static_cast<int>(out.nodes.size()), out.nodes.push_back(in.nodes[tri[k]]);
      local[k] = index[tri[k]];
    }
    out.triangles.push_back(local);
    out.face_ids.push_back(in.face_ids.empty() ? 1 : in.face_ids[t]);
  }
  return out;
}

// A planar square of side `side` in z = 0, two triangles (face 1).
inline Surface square(double side) {
  Surface s;
  s.nodes = {Vec3(0, 0, 0), Vec3(side, 0, 0), Vec3(side, side, 0), Vec3(0, side, 0)};
  s.triangles = {{0, 1, 2}, {0, 2, 3}};
  s.face_ids = {1, 1};
  return s;
}

}  // namespace bicameral::test
