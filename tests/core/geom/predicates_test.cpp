// File: predicates_test.cpp
// orient2d / incircle against an exact integer reference: every input is a
// double that is an integer multiple of 2^-s, so scaling by 2^s gives exact
// integers and the determinants can be evaluated exactly in __int128.
#include "core/geom/predicates.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace bicameral {
namespace {

using i128 = __int128;

std::int64_t scaled(double x, int s) {
  const double k = std::ldexp(x, s);
  EXPECT_EQ(k, std::trunc(k)) << "test input is not a multiple of 2^-" << s;
  EXPECT_LT(std::fabs(k), 0x1p62);
  return static_cast<std::int64_t>(k);
}

Orientation sign128(i128 v) {
  return v > 0 ? Orientation::kPositive : (v < 0 ? Orientation::kNegative : Orientation::kZero);
}

// Exact orient2d on inputs that are multiples of 2^-s.
Orientation orient_ref(const Vec2& a, const Vec2& b, const Vec2& c, int s) {
  const i128 acx = scaled(a.x(), s) - scaled(c.x(), s), acy = scaled(a.y(), s) - scaled(c.y(), s);
  const i128 bcx = scaled(b.x(), s) - scaled(c.x(), s), bcy = scaled(b.y(), s) - scaled(c.y(), s);
  return sign128(acx * bcy - acy * bcx);
}

// Exact incircle; differences must stay below ~2^26 after scaling.
Orientation incircle_ref(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, int s) {
  const i128 dx = scaled(d.x(), s), dy = scaled(d.y(), s);
  const i128 adx = scaled(a.x(), s) - dx, ady = scaled(a.y(), s) - dy;
  const i128 bdx = scaled(b.x(), s) - dx, bdy = scaled(b.y(), s) - dy;
  const i128 cdx = scaled(c.x(), s) - dx, cdy = scaled(c.y(), s) - dy;
  const i128 lim = i128(1) << 27;
  for (i128 v : {adx, ady, bdx, bdy, cdx, cdy}) EXPECT_LT(v < 0 ? -v : v, lim);
  const i128 det = (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
                   (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
                   (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
  return sign128(det);
}


// A minimal signed big integer (32-bit limbs) for an exact reference on
// inputs whose differences are not exact in double.
struct Big {
  bool neg = false;
  std::vector<std::uint32_t> mag;  // little endian, no leading zeros

  static Big from_double(double x, int s) {  // x * 2^s, which must be an integer
    Big b;
    if (x == 0.0) return b;
    int e;
    const double m = std::frexp(std::fabs(x), &e);  // |x| = m * 2^e, m in [0.5, 1)
    std::uint64_t mant = static_cast<std::uint64_t>(std::ldexp(m, 53));
    int shift = e - 53 + s;
    while (shift < 0) {  // drop trailing zero bits
      EXPECT_EQ(mant & 1u, 0u) << "input not a multiple of 2^-s";
      mant >>= 1;
      ++shift;
    }
    b.neg = x < 0;
    b.mag = {static_cast<std::uint32_t>(mant), static_cast<std::uint32_t>(mant >> 32)};
    b.trim();
    for (int k = 0; k < shift; ++k) b.shl1();
    return b;
  }
  void trim() {
    while (!mag.empty() && mag.back() == 0) mag.pop_back();
    if (mag.empty()) neg = false;
  }
  void shl1() {
    std::uint32_t carry = 0;
    for (auto& w : mag) {
      const std::uint32_t nc = w >> 31;
      w = (w << 1) | carry;
      carry = nc;
    }
    if (carry) mag.push_back(carry);
  }
  static int cmp_mag(const Big& a, const Big& b) {
    if (a.mag.size() != b.mag.size()) return a.mag.size() < b.mag.size() ? -1 : 1;
    for (std::size_t i = a.mag.size(); i-- > 0;)
      if (a.mag[i] != b.mag[i]) return a.mag[i] < b.mag[i] ? -1 : 1;
    return 0;
  }
  friend Big operator+(const Big& a, const Big& b) {
    Big r;
    if (a.neg == b.neg) {
      r.neg = a.neg;
      std::uint64_t carry = 0;
      for (std::size_t i = 0; i < std::max(a.mag.size(), b.mag.size()) || carry; ++i) {
        const std::uint64_t v = carry + (i < a.mag.size() ? a.mag[i] : 0) + (i < b.mag.size() ? b.mag[i] : 0);
        r.mag.push_back(static_cast<std::uint32_t>(v));
        carry = v >> 32;
      }
    } else {
      const bool a_big = cmp_mag(a, b) >= 0;
      const Big& x = a_big ? a : b;
      const Big& y = a_big ? b : a;
      r.neg = x.neg;
      std::int64_t borrow = 0;
      for (std::size_t i = 0; i < x.mag.size(); ++i) {
        std::int64_t v = static_cast<std::int64_t>(x.mag[i]) - borrow - (i < y.mag.size() ? y.mag[i] : 0);
        borrow = v < 0;
        if (v < 0) v += (std::int64_t(1) << 32);
        r.mag.push_back(static_cast<std::uint32_t>(v));
      }
    }
    r.trim();
    return r;
  }
  friend Big operator-(const Big& a, Big b) {
    b.neg = !b.neg;
    if (b.mag.empty()) b.neg = false;
    return a + b;
  }
  friend Big operator*(const Big& a, const Big& b) {
    Big r;
    if (a.mag.empty() || b.mag.empty()) return r;
    std::vector<std::uint64_t> acc(a.mag.size() + b.mag.size() + 1, 0);
    for (std::size_t i = 0; i < a.mag.size(); ++i) {
      std::uint64_t carry = 0;
      for (std::size_t j = 0; j < b.mag.size(); ++j) {
        const std::uint64_t v = acc[i + j] + static_cast<std::uint64_t>(a.mag[i]) * b.mag[j] + carry;
        acc[i + j] = v & 0xFFFFFFFFu;
        carry = v >> 32;
      }
      acc[i + b.mag.size()] += carry;
    }
    for (auto v : acc) r.mag.push_back(static_cast<std::uint32_t>(v));
    r.neg = a.neg != b.neg;
    r.trim();
    return r;
  }
  Orientation sign() const {
    return mag.empty() ? Orientation::kZero : (neg ? Orientation::kNegative : Orientation::kPositive);
  }
};

Orientation incircle_big(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, int s) {
  const Big dx = Big::from_double(d.x(), s), dy = Big::from_double(d.y(), s);
  const Big adx = Big::from_double(a.x(), s) - dx, ady = Big::from_double(a.y(), s) - dy;
  const Big bdx = Big::from_double(b.x(), s) - dx, bdy = Big::from_double(b.y(), s) - dy;
  const Big cdx = Big::from_double(c.x(), s) - dx, cdy = Big::from_double(c.y(), s) - dy;
  const Big det = (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) + (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
                  (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
  return det.sign();
}

double naive_orient(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (a.x() - c.x()) * (b.y() - c.y()) - (a.y() - c.y()) * (b.x() - c.x());
}

TEST(Orient2d, SimpleTurns) {
  EXPECT_EQ(orient2d({0, 0}, {1, 0}, {0, 1}), Orientation::kPositive);
  EXPECT_EQ(orient2d({0, 0}, {0, 1}, {1, 0}), Orientation::kNegative);
  EXPECT_EQ(orient2d({0, 0}, {1, 1}, {2, 2}), Orientation::kZero);
  EXPECT_EQ(orient2d({1, 1}, {1, 1}, {5, -3}), Orientation::kZero);
}

// The classic failure of the naive formula (Kettner et al., "Classroom
// examples of robustness problems"): p on a 256 x 256 grid of steps 2^-53
// around (0.5, 0.5), q = (12, 12), r = (24, 24).
TEST(Orient2d, MatchesExactOnFailureGrid) {
  const Vec2 q(12, 12), r(24, 24);
  int naive_wrong = 0, zeros = 0;
  for (int i = 0; i < 256; ++i) {
    for (int j = 0; j < 256; ++j) {
      const Vec2 p(0.5 + std::ldexp(i, -53), 0.5 + std::ldexp(j, -53));
      const Orientation exact = orient_ref(p, q, r, 53);
      ASSERT_EQ(orient2d(p, q, r), exact) << i << " " << j;
      ASSERT_EQ(orient2d(q, r, p), exact);
      ASSERT_EQ(orient2d(r, p, q), exact);
      const double nv = naive_orient(p, q, r);
      const Orientation naive = nv > 0 ? Orientation::kPositive : (nv < 0 ? Orientation::kNegative : Orientation::kZero);
      naive_wrong += naive != exact;
      zeros += exact == Orientation::kZero;
    }
  }
  // The grid must really exercise the exact stage.
  EXPECT_GT(naive_wrong, 1000);
  EXPECT_EQ(zeros, 256);  // exactly the diagonal i == j is collinear
}

TEST(Orient2d, NearlyCollinearRandomMatchesExact) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(1.0, 2.0);
  for (int it = 0; it < 20000; ++it) {
    const Vec2 a(u(rng), u(rng)), b(u(rng), u(rng));
    const double t = u(rng) - 1.0;
    Vec2 c = a + t * (b - a);  // rounded: collinear to within an ulp or so
    if (c.x() < 1.0 || c.y() < 1.0 || c.x() >= 2.0 || c.y() >= 2.0) continue;
    const int k = static_cast<int>(rng() % 5) - 2;
    for (int s = 0; s < std::abs(k); ++s) c.x() = std::nextafter(c.x(), k > 0 ? 3.0 : 0.0);
    const Orientation exact = orient_ref(a, b, c, 52);
    ASSERT_EQ(orient2d(a, b, c), exact);
    ASSERT_EQ(orient2d(b, a, c), static_cast<Orientation>(-static_cast<int>(exact)));
  }
}

TEST(Orient2d, LargeOffsetCollinearPoints) {
  // Collinear points far from the origin: x = 2^40 + k, y = 2^40 + 3k.
  const double base = 0x1p40;
  for (int k = 1; k < 200; ++k) {
    const Vec2 a(base, base), b(base + k, base + 3 * k), c(base + 2 * k, base + 6 * k);
    EXPECT_EQ(orient2d(a, b, c), Orientation::kZero);
    const Vec2 up(c.x(), std::nextafter(c.y(), 1e300)), down(c.x(), std::nextafter(c.y(), 0.0));
    EXPECT_EQ(orient2d(a, b, up), Orientation::kPositive);
    EXPECT_EQ(orient2d(a, b, down), Orientation::kNegative);
  }
}

TEST(InCircle, SimpleCases) {
  const Vec2 a(0, 0), b(1, 0), c(0, 1);
  EXPECT_EQ(incircle(a, b, c, {0.5, 0.5}), Orientation::kPositive);
  EXPECT_EQ(incircle(a, b, c, {1, 1}), Orientation::kZero);
  EXPECT_EQ(incircle(a, b, c, {2, 2}), Orientation::kNegative);
  // Orientation of (a, b, c) flips the answer (the predicate is a determinant).
  EXPECT_EQ(incircle(a, c, b, {0.5, 0.5}), Orientation::kNegative);
}

// Cocircular Pythagorean points on a circle of radius 5 * 2^10 centred at
// (2^40, 2^40); each coordinate then perturbed by -1, 0 or +1 ulp.
TEST(InCircle, CocircularPointsPerturbedByOneUlp) {
  const double cx = 0x1p40, cy = 0x1p40, k = 1024.0;
  const Vec2 pts[8] = {{cx + 3 * k, cy + 4 * k}, {cx - 4 * k, cy + 3 * k}, {cx - 5 * k, cy},
                       {cx - 3 * k, cy - 4 * k}, {cx, cy - 5 * k},         {cx + 4 * k, cy - 3 * k},
                       {cx + 5 * k, cy},         {cx, cy + 5 * k}};
  int positives = 0, negatives = 0, zeros = 0;
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j) {
      for (int l = 0; l < 8; ++l) {
        for (int m = 0; m < 8; ++m) {
          if (i == j || i == l || i == m || j == l || j == m || l == m) continue;
          for (int dxs = -1; dxs <= 1; ++dxs) {
            for (int dys = -1; dys <= 1; ++dys) {
              Vec2 d = pts[m];
              if (dxs) d.x() = std::nextafter(d.x(), dxs > 0 ? 1e300 : 0.0);
              if (dys) d.y() = std::nextafter(d.y(), dys > 0 ? 1e300 : 0.0);
              const Orientation exact = incircle_ref(pts[i], pts[j], pts[l], d, 13);
              ASSERT_EQ(incircle(pts[i], pts[j], pts[l], d), exact) << i << j << l << m << dxs << dys;
              positives += exact == Orientation::kPositive;
              negatives += exact == Orientation::kNegative;
              zeros += exact == Orientation::kZero;
            }
          }
        }
      }
    }
  }
  EXPECT_GT(positives, 1000);
  EXPECT_GT(negatives, 1000);
  EXPECT_EQ(zeros, 8 * 7 * 6 * 5);  // unperturbed: exactly on the circle
}

TEST(InCircle, RandomIntegerPointsMatchExact) {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> u(-8, 8);
  int zeros = 0;
  for (int it = 0; it < 50000; ++it) {
    // Small integers scaled far from the origin: many exact ties.
    const double off = 0x1p30;
    auto pt = [&]() { return Vec2(off + u(rng), off + u(rng)); };
    const Vec2 a = pt(), b = pt(), c = pt(), d = pt();
    const Orientation exact = incircle_ref(a, b, c, d, 0);
    ASSERT_EQ(incircle(a, b, c, d), exact);
    ASSERT_EQ(incircle(b, c, a, d), exact);  // cyclic permutation keeps the sign
    ASSERT_EQ(orient2d(a, b, c), orient_ref(a, b, c, 0));
    zeros += exact == Orientation::kZero;
  }
  EXPECT_GT(zeros, 100);
}

// Random quadruples of the many lattice points on x^2 + y^2 = 5525^2, placed
// around (2^40, 2^40), with d nudged by up to one ulp per coordinate.
TEST(InCircle, LatticeCirclePointsMatchExact) {
  const int r = 5525;
  std::vector<Vec2> pts;
  const double base = 0x1p40;
  for (int x = -r; x <= r; ++x) {
    const long long y2 = 1LL * r * r - 1LL * x * x;
    const long long y = std::llround(std::sqrt(static_cast<double>(y2)));
    if (y * y != y2) continue;
    pts.emplace_back(base + x, base + y);
    if (y != 0) pts.emplace_back(base + x, base - y);
  }
  ASSERT_GE(pts.size(), 40u);
  std::mt19937_64 rng(5);
  int zeros = 0, nonzeros = 0;
  for (int it = 0; it < 20000; ++it) {
    const Vec2 a = pts[rng() % pts.size()], b = pts[rng() % pts.size()], c = pts[rng() % pts.size()];
    Vec2 d = pts[rng() % pts.size()];
    const int dxs = static_cast<int>(rng() % 3) - 1, dys = static_cast<int>(rng() % 3) - 1;
    if (dxs) d.x() = std::nextafter(d.x(), dxs > 0 ? 1e300 : 0.0);
    if (dys) d.y() = std::nextafter(d.y(), dys > 0 ? 1e300 : 0.0);
    const Orientation exact = incircle_ref(a, b, c, d, 13);
    ASSERT_EQ(incircle(a, b, c, d), exact);
    (exact == Orientation::kZero ? zeros : nonzeros)++;
  }
  EXPECT_GT(zeros, 1000);
  EXPECT_GT(nonzeros, 1000);
}


// Points of very different magnitudes (so that a - d etc. are rounded and
// the full exact stage runs), d on the circumcircle to within a few ulps.
// Reference: big-integer arithmetic on the inputs scaled by 2^100.
TEST(InCircle, MixedMagnitudesNearCircleMatchBigInteger) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> ex(-40, 0);
  const auto coord = [&]() {
    double v = std::ldexp(u(rng), ex(rng));
    return std::ldexp(std::round(std::ldexp(v, 100)), -100);  // multiple of 2^-100
  };
  int zeros = 0, pos = 0, neg = 0;
  for (int it = 0; it < 3000; ++it) {
    const Vec2 a(coord(), coord()), b(coord(), coord()), c(coord(), coord());
    const double det = naive_orient(a, b, c);
    if (det == 0.0) continue;
    const double ax = a.x() - c.x(), ay = a.y() - c.y(), bx = b.x() - c.x(), by = b.y() - c.y();
    const double la = ax * ax + ay * ay, lb = bx * bx + by * by;
    const Vec2 o(c.x() + (by * la - ay * lb) / (2 * det), c.y() + (ax * lb - bx * la) / (2 * det));
    const double th = (rng() % 6283) * 1e-3;
    const double r = (a - o).norm();
    Vec2 d(o.x() + r * std::cos(th), o.y() + r * std::sin(th));
    if (!(std::fabs(d.x()) < 4 && std::fabs(d.y()) < 4)) continue;
    d.x() = std::ldexp(std::round(std::ldexp(d.x(), 100)), -100);
    d.y() = std::ldexp(std::round(std::ldexp(d.y(), 100)), -100);
    const Orientation exact = incircle_big(a, b, c, d, 100);
    ASSERT_EQ(incircle(a, b, c, d), exact) << it;
    ASSERT_EQ(incircle(c, a, b, d), exact) << it;
    (exact == Orientation::kZero ? zeros : exact == Orientation::kPositive ? pos : neg)++;
  }
  // Exact ties: d equal to one of a, b, c lies on the circle.
  const Vec2 a(coord(), coord()), b(coord(), coord()), c(coord(), coord());
  EXPECT_EQ(incircle(a, b, c, a), Orientation::kZero);
  EXPECT_EQ(incircle(a, b, c, c), Orientation::kZero);
  EXPECT_GT(pos, 100);
  EXPECT_GT(neg, 100);
}

}  // namespace
}  // namespace bicameral
