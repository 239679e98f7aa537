// Private to the decimation: the quadric error metric of Garland and Heckbert 1997
// reduced to lines in the plane (paper section 4.2): a Quadric sums the squared
// distances to length-weighted lines through the boundary edges, and LineLookup gives
// each edge's line terms, from a table for the crack-midpoint edge vectors.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

#include "support/simd.h"
#include "tutrace/geometry.h"

namespace tutrace::detail {

// The part of an edge's weighted line quadric that depends only on the edge vector d:
// the unit normal n, the weight w = |d| (the edge length) and the products w n_i n_j.
struct LineTerms {
  bool empty = true;  // d = 0: no line
  double nx = 0.0, ny = 0.0, w = 0.0, w_nx = 0.0, w_ny = 0.0, a11 = 0.0, a12 = 0.0, a22 = 0.0;

  LineTerms() = default;
  explicit LineTerms(Vec2 d) {
    w = norm(d);
    if (w <= 0.0) return;
    empty = false;
    nx = -d.y / w;
    ny = d.x / w;
    w_nx = w * nx;
    w_ny = w * ny;
    a11 = w_nx * nx;
    a12 = w_nx * ny;
    a22 = w_ny * ny;
  }
};

// Edges between crack midpoints are one of 8 vectors with components in {0, +-0.5, +-1}:
// their terms come from a table (no sqrt or division per boundary edge), built by the
// same expressions, so the quadrics are the same to the bit. Other vectors: computed
// (see LineLookup).
class LineTable {
 public:
  LineTable() {
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j) terms_[static_cast<std::size_t>(5 * i + j)] = LineTerms({0.5 * (i - 2), 0.5 * (j - 2)});
  }
  // The table's entry for d, or nullptr.
  const LineTerms* find(Vec2 d) const {
    const double u = 2.0 * d.x + 2.0, v = 2.0 * d.y + 2.0;  // exact for half-integers
    if (u >= 0.0 && u <= 4.0 && v >= 0.0 && v <= 4.0) {
      const int i = static_cast<int>(u), j = static_cast<int>(v);
      if (i == u && j == v) return &terms_[static_cast<std::size_t>(5 * i + j)];
    }
    return nullptr;
  }

 private:
  std::array<LineTerms, 25> terms_;
};

// The terms of the edges along a polygon: consecutive edges mostly repeat their vector
// (straight runs) or alternate between two (a digital line of any slope steps along
// two vectors), so the last two table entries are tried first. Equal vectors (== also
// equates -0 and +0, as the table's index does) have the same entry; computed terms
// are not reused.
class LineLookup {
 public:
  explicit LineLookup(const LineTable& table) : table_(table) {}
  const LineTerms& of(Vec2 d) {
    if (d.x == recent_[0].d.x && d.y == recent_[0].d.y) return *recent_[0].terms;
    if (d.x == recent_[1].d.x && d.y == recent_[1].d.y) {
      std::swap(recent_[0], recent_[1]);
      return *recent_[0].terms;
    }
    const LineTerms* found = table_.find(d);
    if (found != nullptr) {
      recent_[1] = recent_[0];
      recent_[0] = {d, found};
      return *found;
    }
    other_ = LineTerms(d);
    return other_;
  }

 private:
  static constexpr Vec2 kNoEntry{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  struct Entry {
    Vec2 d;  // the vector of terms (NaN: equal to none)
    const LineTerms* terms;
  };
  const LineTable& table_;
  Entry recent_[2] = {{kNoEntry, nullptr}, {kNoEntry, nullptr}};  // the last used first
  LineTerms other_;
};

// Sum of squared distances to weighted lines: q(p) = p^T A p + 2 b^T p + c.
struct Quadric {
  double a11 = 0.0, a12 = 0.0, a22 = 0.0, b1 = 0.0, b2 = 0.0, c = 0.0;

  // The line through p along an edge with terms t, weighted by the edge length.
  void addLine(Vec2 p, const LineTerms& t) {
    if (t.empty) return;
    const double c0 = -(t.nx * p.x + t.ny * p.y);
    a11 += t.a11;
    a12 += t.a12;
    a22 += t.a22;
    b1 += t.w_nx * c0;
    b2 += t.w_ny * c0;
    c += t.w * c0 * c0;
  }
  Quadric& operator+=(const Quadric& o) {
    a11 += o.a11; a12 += o.a12; a22 += o.a22; b1 += o.b1; b2 += o.b2; c += o.c;
    return *this;
  }
  double eval(Vec2 p) const {
    double v = a11 * p.x * p.x + 2.0 * a12 * p.x * p.y + a22 * p.y * p.y + 2.0 * (b1 * p.x + b2 * p.y) + c;
    return std::max(v, 0.0);  // rounding can dip below the true minimum of 0
  }
  // Gradient / 2 at p: A p + b.
  Vec2 halfGradient(Vec2 p) const { return {a11 * p.x + a12 * p.y + b1, a12 * p.x + a22 * p.y + b2}; }
  // A^+ r with the eigenvalues of A below 1e-6 of the largest treated as zero (what a
  // thresholded SVD gives; A is symmetric, so its eigen-decomposition is its SVD and
  // has a closed form in 2-D).
  Vec2 pseudoInverseTimes(Vec2 r) const {
    const double mean = 0.5 * (a11 + a22), half_diff = 0.5 * (a11 - a22);
    const double radius = sqrtNoErrno(half_diff * half_diff + a12 * a12);
    const double l1 = mean + radius, l2 = mean - radius;  // l1 >= l2
    const double largest = std::max(std::abs(l1), std::abs(l2));
    if (!(largest > 0.0)) return {0.0, 0.0};
    // Unit eigenvector of l1, from whichever of two parallel forms is better conditioned.
    Vec2 u = half_diff >= 0.0 ? Vec2{half_diff + radius, a12} : Vec2{a12, radius - half_diff};
    const double u_len = sqrtNoErrno(u.x * u.x + u.y * u.y);  // norm(u)
    u = u_len > 0.0 ? (1.0 / u_len) * u : Vec2{1.0, 0.0};  // radius 0: A = l1 I
    const Vec2 u2{-u.y, u.x};
    const double threshold = 1e-6 * largest;
    Vec2 x{0.0, 0.0};
    if (std::abs(l1) > threshold) x = x + (dot(u, r) / l1) * u;
    if (std::abs(l2) > threshold) x = x + (dot(u2, r) / l2) * u2;
    return x;
  }
};

}  // namespace tutrace::detail
