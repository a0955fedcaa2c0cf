// File: predicates.cpp
// Robust orient2d and incircle (Shewchuk 1997). Each predicate first
// evaluates its determinant in plain floating point together with a proven
// bound on the rounding error; only when the bound cannot certify the sign is
// the determinant recomputed exactly as a floating-point expansion (a sum of
// non-overlapping doubles whose sign is the sign of its largest component).
//
// Assumptions (those of the method): IEEE-754 binary64 with round-to-nearest-
// even, no extended precision and no fused multiply-add contraction (this
// library is compiled with -ffp-contract=off), and no overflow or underflow in
// the products (|coordinates| within about 1e-140 .. 1e140). The filters
// are inline in predicates.h; this file holds what they fall back to.
#include "core/geom/predicates.h"

#include <cmath>

namespace bicameral {
namespace {

// Half an ulp of 1 (2^-53) and Dekker's splitter 2^27 + 1.
constexpr double kSplitter = 134217729.0;

// --- error-free transformations ------------------------------------------

// x + y == a + b exactly, x = fl(a + b). Requires |a| >= |b| (or a == 0).
inline void fast_two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bv = x - a;
  y = b - bv;
}

// x + y == a + b exactly, x = fl(a + b); no ordering requirement (Knuth).
inline void two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bv = x - a;
  const double av = x - bv;
  const double br = b - bv;
  const double ar = a - av;
  y = ar + br;
}

// x + y == a - b exactly, x = fl(a - b).
inline void two_diff(double a, double b, double& x, double& y) {
  x = a - b;
  const double bv = a - x;
  const double av = x + bv;
  const double br = bv - b;
  const double ar = a - av;
  y = ar + br;
}

// a == hi + lo with hi, lo holding at most 26 significant bits each.
inline void split(double a, double& hi, double& lo) {
  const double c = kSplitter * a;
  const double abig = c - a;
  hi = c - abig;
  lo = a - hi;
}

// x + y == a * b exactly, x = fl(a * b) (Dekker / Veltkamp).
inline void two_product(double a, double b, double& x, double& y) {
  x = a * b;
  double ahi, alo, bhi, blo;
  split(a, ahi, alo);
  split(b, bhi, blo);
  const double err1 = x - ahi * bhi;
  const double err2 = err1 - alo * bhi;
  const double err3 = err2 - ahi * blo;
  y = alo * blo - err3;
}

// --- expansion arithmetic --------------------------------------------------
// An expansion is an array of doubles in increasing order of magnitude, non-
// overlapping, without zeros; its value is the exact sum of the components.

// h = e + f (Shewchuk's FAST-EXPANSION-SUM with zero elimination). h must
// have room for elen + flen components; returns the length of h.
int expansion_sum(int elen, const double* e, int flen, const double* f, double* h) {
  if (elen == 0) {
    for (int i = 0; i < flen; ++i) h[i] = f[i];
    return flen;
  }
  if (flen == 0) {
    for (int i = 0; i < elen; ++i) h[i] = e[i];
    return elen;
  }
  // Merge by magnitude, then sweep the merged sequence with a running sum.
  int ei = 0, fi = 0;
  auto next = [&]() -> double {
    if (fi >= flen || (ei < elen && std::fabs(e[ei]) < std::fabs(f[fi]))) return e[ei++];
    return f[fi++];
  };
  double q = next();
  double g = next();
  double hh;
  int hlen = 0;
  fast_two_sum(g, q, q, hh);
  if (hh != 0.0) h[hlen++] = hh;
  while (ei < elen || fi < flen) {
    g = next();
    two_sum(q, g, q, hh);
    if (hh != 0.0) h[hlen++] = hh;
  }
  if (q != 0.0 || hlen == 0) h[hlen++] = q;
  return hlen;
}

// h = b * e (SCALE-EXPANSION with zero elimination); h needs 2 * elen slots.
int scale_expansion(int elen, const double* e, double b, double* h) {
  int hlen = 0;
  double q, hh, product1, product0, sum;
  two_product(e[0], b, q, hh);
  if (hh != 0.0) h[hlen++] = hh;
  for (int i = 1; i < elen; ++i) {
    two_product(e[i], b, product1, product0);
    two_sum(q, product0, sum, hh);
    if (hh != 0.0) h[hlen++] = hh;
    fast_two_sum(product1, sum, q, hh);
    if (hh != 0.0) h[hlen++] = hh;
  }
  if (q != 0.0 || hlen == 0) h[hlen++] = q;
  return hlen;
}

int negate(int elen, double* e) {
  for (int i = 0; i < elen; ++i) e[i] = -e[i];
  return elen;
}

Orientation sign_of_expansion(int elen, const double* e) {
  const double top = e[elen - 1];  // the largest component decides the sign
  if (top > 0.0) return Orientation::kPositive;
  if (top < 0.0) return Orientation::kNegative;
  return Orientation::kZero;
}

// px * qy - qx * py exactly, as an expansion of at most 4 components.
int cross_exact(const Vec2& p, const Vec2& q, double* h) {
  double a[2], b[2];
  two_product(p.x(), q.y(), a[1], a[0]);
  two_product(q.x(), p.y(), b[1], b[0]);
  negate(2, b);
  // Two-component outputs may contain zeros; expansion_sum tolerates them
  // as inputs and removes them from its output.
  return expansion_sum(2, a, 2, b, h);
}

// det [[px py 1] [qx qy 1] [rx ry 1]] = pq + qr + rp, at most 12 components.
int minor_exact(const Vec2& p, const Vec2& q, const Vec2& r, double* h) {
  double pq[4], qr[4], rp[4], t[8];
  const int n1 = cross_exact(p, q, pq);
  const int n2 = cross_exact(q, r, qr);
  const int n3 = cross_exact(r, p, rp);
  const int nt = expansion_sum(n1, pq, n2, qr, t);
  return expansion_sum(nt, t, n3, rp, h);
}

// (px^2 + py^2) * m exactly: px * (px * m) + py * (py * m). h needs 8 * mlen.
int lift_times(const Vec2& p, int mlen, const double* m, double* h) {
  double x1[24], x2[48], y1[24], y2[48];
  const int nx1 = scale_expansion(mlen, m, p.x(), x1);
  const int nx2 = scale_expansion(nx1, x1, p.x(), x2);
  const int ny1 = scale_expansion(mlen, m, p.y(), y1);
  const int ny2 = scale_expansion(ny1, y1, p.y(), y2);
  return expansion_sum(nx2, x2, ny2, y2, h);
}

Orientation orient2d_exact(const Vec2& a, const Vec2& b, const Vec2& c) {
  double m[12];
  const int n = minor_exact(a, b, c, m);
  return sign_of_expansion(n, m);
}

// D = la*M(bcd) - lb*M(acd) + lc*M(abd) - ld*M(abc): the 4x4 lifted
// determinant with rows (x, y, x^2 + y^2, 1), expanded along the lift column.
// It equals the translated 3x3 determinant that incircle() filters.
Orientation incircle_exact(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  double m[12], ta[96], tb[96], tc[96], td[96], s1[192], s2[192], total[384];
  int n = minor_exact(b, c, d, m);
  const int na = lift_times(a, n, m, ta);
  n = minor_exact(a, c, d, m);
  const int nb = negate(lift_times(b, n, m, tb), tb);
  n = minor_exact(a, b, d, m);
  const int nc = lift_times(c, n, m, tc);
  n = minor_exact(a, b, c, m);
  const int nd = negate(lift_times(d, n, m, td), td);
  const int n1 = expansion_sum(na, ta, nb, tb, s1);
  const int n2 = expansion_sum(nc, tc, nd, td, s2);
  const int nt = expansion_sum(n1, s1, n2, s2, total);
  return sign_of_expansion(nt, total);
}

// The translated incircle determinant evaluated exactly from differences
// that are themselves exact (no rounding in a - d etc.): degree 3 in the
// differences, at most 96 components (Shewchuk's stage B without the tails).
Orientation incircle_exact_from_differences(double adx, double ady, double bdx, double bdy, double cdx,
                                            double cdy) {
  const auto cross = [](double px, double py, double qx, double qy, double* h) {
    double a[2], b[2];
    two_product(px, qy, a[1], a[0]);
    two_product(qx, py, b[1], b[0]);
    negate(2, b);
    return expansion_sum(2, a, 2, b, h);
  };
  // lift(p) * m with lift = px^2 + py^2, as px*(px*m) + py*(py*m).
  const auto lifted = [](double px, double py, int mlen, const double* m, double* h) {
    double x1[8], x2[16], y1[8], y2[16];
    const int nx1 = scale_expansion(mlen, m, px, x1);
    const int nx2 = scale_expansion(nx1, x1, px, x2);
    const int ny1 = scale_expansion(mlen, m, py, y1);
    const int ny2 = scale_expansion(ny1, y1, py, y2);
    return expansion_sum(nx2, x2, ny2, y2, h);
  };
  double bc[4], ca[4], ab[4], adet[32], bdet[32], cdet[32], abdet[64], total[96];
  const int nbc = cross(bdx, bdy, cdx, cdy, bc);
  const int nca = cross(cdx, cdy, adx, ady, ca);
  const int nab = cross(adx, ady, bdx, bdy, ab);
  const int na = lifted(adx, ady, nbc, bc, adet);
  const int nb = lifted(bdx, bdy, nca, ca, bdet);
  const int nc = lifted(cdx, cdy, nab, ab, cdet);
  const int nab2 = expansion_sum(na, adet, nb, bdet, abdet);
  const int nt = expansion_sum(nab2, abdet, nc, cdet, total);
  return sign_of_expansion(nt, total);
}

}  // namespace

namespace predicates_detail {

// The filter (predicates.h) could not certify the sign.
Orientation orient2d_uncertain(const Vec2& a, const Vec2& b, const Vec2& c) {
  // Differences without rounding error (the usual case for nearby points,
  // Sterbenz): the 2x2 determinant is then exact in 4 components.
  double acx, acxt, acy, acyt, bcx, bcxt, bcy, bcyt;
  two_diff(a.x(), c.x(), acx, acxt);
  two_diff(a.y(), c.y(), acy, acyt);
  two_diff(b.x(), c.x(), bcx, bcxt);
  two_diff(b.y(), c.y(), bcy, bcyt);
  if (acxt == 0.0 && acyt == 0.0 && bcxt == 0.0 && bcyt == 0.0) {
    double l[2], r[2], h[4];
    two_product(acx, bcy, l[1], l[0]);
    two_product(acy, bcx, r[1], r[0]);
    negate(2, r);
    const int n = expansion_sum(2, l, 2, r, h);
    return sign_of_expansion(n, h);
  }
  return orient2d_exact(a, b, c);
}

Orientation incircle_uncertain(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double adx = a.x() - d.x(), ady = a.y() - d.y();
  const double bdx = b.x() - d.x(), bdy = b.y() - d.y();
  const double cdx = c.x() - d.x(), cdy = c.y() - d.y();
  // Exact differences (every rounding error zero): evaluate from them.
  const auto exact_diff = [](double p, double q) {
    double x, y;
    two_diff(p, q, x, y);
    return y == 0.0;
  };
  if (exact_diff(a.x(), d.x()) && exact_diff(a.y(), d.y()) && exact_diff(b.x(), d.x()) &&
      exact_diff(b.y(), d.y()) && exact_diff(c.x(), d.x()) && exact_diff(c.y(), d.y()))
    return incircle_exact_from_differences(adx, ady, bdx, bdy, cdx, cdy);
  return incircle_exact(a, b, c, d);
}

}  // namespace predicates_detail

}  // namespace bicameral
