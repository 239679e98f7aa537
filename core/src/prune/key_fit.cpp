#include "prune/key_fit.h"

#include <algorithm>
#include <cmath>

namespace tutrace::detail {

namespace {

struct Sym2 {  // symmetric 2x2
  double xx = 0.0, xy = 0.0, yy = 0.0;
};
struct Mat2 {
  double a = 0.0, b = 0.0, c = 0.0, d = 0.0;  // [a b; c d]
};

Mat2 full(const Sym2& s) { return {s.xx, s.xy, s.xy, s.yy}; }
Mat2 operator*(const Mat2& p, const Mat2& q) {
  return {p.a * q.a + p.b * q.c, p.a * q.b + p.b * q.d, p.c * q.a + p.d * q.c, p.c * q.b + p.d * q.d};
}
Mat2 operator-(const Mat2& p, const Mat2& q) { return {p.a - q.a, p.b - q.b, p.c - q.c, p.d - q.d}; }
Vec2 apply(const Mat2& m, Vec2 v) { return {m.a * v.x + m.b * v.y, m.c * v.x + m.d * v.y}; }
Mat2 inverse(const Mat2& m) {
  const double det = m.a * m.d - m.b * m.c;
  if (!(std::abs(det) > 1e-300)) return {0, 0, 0, 0};
  return {m.d / det, -m.b / det, -m.c / det, m.a / det};
}

}  // namespace

KeyFitProblem KeyFitProblem::make(const AnimatedPolygon& local, const AnimatedPolygon& image,
                                  const std::vector<Affine2>& frame_transform) {
  KeyFitProblem problem;
  problem.local = local;
  problem.frame_transform = frame_transform;
  const int n = local.vertex_count, frames = local.frame_count;
  problem.weight.assign(static_cast<std::size_t>(frames) * n * 3, 0.0);
  for (int f = 0; f < frames; ++f) {
    const Affine2 m = frame_transform.empty() ? Affine2{} : frame_transform[f];
    for (int i = 0; i < n; ++i) {
      // The nearest distinct neighbours: stacked vertices get the same weight, so they
      // stay stacked exactly (rounding apart would make edges of 1e-13 px that cross).
      const Vec2 here = image.at(i, f);
      int next = (i + 1) % n, prev = (i + n - 1) % n;
      for (int step = 0; step < n && image.at(next, f) == here; ++step) next = (next + 1) % n;
      for (int step = 0; step < n && image.at(prev, f) == here; ++step) prev = (prev + n - 1) % n;
      Vec2 tangent = image.at(next, f) - image.at(prev, f);
      const double length = norm(tangent);
      tangent = length > 0.0 ? (1.0 / length) * tangent : Vec2{1.0, 0.0};
      const Vec2 normal{-tangent.y, tangent.x};
      // W = n n^T + w t t^T in the image; in shape coordinates A^T W A, A = [a c; b d].
      const double w = kTangentialWeight;
      const Sym2 image_weight{normal.x * normal.x + w * tangent.x * tangent.x,
                              normal.x * normal.y + w * tangent.x * tangent.y,
                              normal.y * normal.y + w * tangent.y * tangent.y};
      const Mat2 a{m.a, m.c, m.b, m.d}, at{m.a, m.b, m.c, m.d};
      const Mat2 h = at * full(image_weight) * a;
      double* out = &problem.weight[(static_cast<std::size_t>(f) * n + i) * 3];
      out[0] = h.a, out[1] = 0.5 * (h.b + h.c), out[2] = h.d;
    }
  }
  return problem;
}

void interpolate(const std::vector<int>& keys, const std::vector<Vec2>& values, int n, int j, int f, Vec2* out) {
  const int a = keys[j], b = keys[j + 1];
  const double t = static_cast<double>(f - a) / (b - a);
  const Vec2* va = &values[static_cast<std::size_t>(j) * n];
  const Vec2* vb = &values[static_cast<std::size_t>(j + 1) * n];
  for (int i = 0; i < n; ++i) out[i] = lerp(va[i], vb[i], t);
}

void fitKeys(const KeyFitProblem& problem, const std::vector<int>& keys, int first_free, int last_free,
             std::vector<Vec2>& values, const double* frame_weight) {
  const int n = problem.vertices();
  const int key_count = static_cast<int>(keys.size());
  values.resize(static_cast<std::size_t>(key_count) * n);
  first_free = std::max(first_free, 0);
  last_free = std::min(last_free, key_count - 1);
  if (first_free > last_free) return;
  const int free_count = last_free - first_free + 1;
  // The frames that touch a free key: the spans on both sides of the free range.
  const int first_span = std::max(first_free - 1, 0), last_span = std::min(last_free, key_count - 2);
  std::vector<Mat2> diagonal(free_count), upper(free_count);
  std::vector<Vec2> rhs(free_count);
  for (int i = 0; i < n; ++i) {
    std::fill(diagonal.begin(), diagonal.end(), Mat2{});
    std::fill(upper.begin(), upper.end(), Mat2{});
    std::fill(rhs.begin(), rhs.end(), Vec2{});
    // A light pull to each key's own tracked position keeps the system well posed
    // (a key whose frames all weigh nothing in some direction).
    constexpr double kAnchor = 1e-6;
    for (int j = first_free; j <= last_free; ++j) {
      Mat2& d = diagonal[j - first_free];
      d.a += kAnchor, d.d += kAnchor;
      rhs[j - first_free] = rhs[j - first_free] + kAnchor * problem.local.at(i, keys[j]);
    }
    auto add = [&](int j, double alpha, int k, double beta, const Mat2& h, Vec2 target) {
      // A frame whose in-between is alpha * key j + beta * key k (k = j + 1).
      const bool free_j = j >= first_free && j <= last_free, free_k = k >= first_free && k <= last_free;
      const Vec2 hv = apply(h, target);
      Vec2 fixed{0, 0};  // contribution of the fixed keys to this frame's in-between
      if (!free_j) fixed = fixed + alpha * values[static_cast<std::size_t>(j) * n + i];
      if (!free_k && beta != 0.0) fixed = fixed + beta * values[static_cast<std::size_t>(k) * n + i];
      const Vec2 residual_target = hv - apply(h, fixed);
      if (free_j) {
        Mat2& d = diagonal[j - first_free];
        d.a += alpha * alpha * h.a, d.b += alpha * alpha * h.b, d.c += alpha * alpha * h.c, d.d += alpha * alpha * h.d;
        rhs[j - first_free] = rhs[j - first_free] + alpha * residual_target;
      }
      if (free_k && beta != 0.0) {
        Mat2& d = diagonal[k - first_free];
        d.a += beta * beta * h.a, d.b += beta * beta * h.b, d.c += beta * beta * h.c, d.d += beta * beta * h.d;
        rhs[k - first_free] = rhs[k - first_free] + beta * residual_target;
      }
      if (free_j && free_k && beta != 0.0) {
        Mat2& u = upper[j - first_free];
        u.a += alpha * beta * h.a, u.b += alpha * beta * h.b, u.c += alpha * beta * h.c, u.d += alpha * beta * h.d;
      }
    };
    for (int j = first_span; j <= last_span; ++j) {
      const int a = keys[j], b = keys[j + 1];
      // Each frame once: a span owns its first frame, the last span its last one too.
      const int end = j + 1 == key_count - 1 ? b : b - 1;
      for (int f = a; f <= end; ++f) {
        const double t = static_cast<double>(f - a) / (b - a);
        const double* w = &problem.weight[(static_cast<std::size_t>(f) * n + i) * 3];
        const double s = frame_weight ? frame_weight[f] : 1.0;
        add(j, 1.0 - t, j + 1, t, Mat2{s * w[0], s * w[1], s * w[1], s * w[2]}, problem.local.at(i, f));
      }
    }
    // Block Thomas: forward elimination, then back substitution (the matrix is
    // symmetric, so the lower blocks are the upper ones transposed).
    std::vector<Mat2>& c = upper;
    std::vector<Mat2> c_prime(free_count);
    std::vector<Vec2> d_prime(free_count);
    for (int j = 0; j < free_count; ++j) {
      Mat2 m = diagonal[j];
      Vec2 r = rhs[j];
      if (j > 0) {
        const Mat2 lower{c[j - 1].a, c[j - 1].c, c[j - 1].b, c[j - 1].d};  // transposed
        m = m - lower * c_prime[j - 1];
        r = r - apply(lower, d_prime[j - 1]);
      }
      const Mat2 inv = inverse(m);
      c_prime[j] = inv * c[j];
      d_prime[j] = apply(inv, r);
    }
    for (int j = free_count - 1; j >= 0; --j) {
      Vec2 x = d_prime[j];
      if (j + 1 < free_count) x = x - apply(c_prime[j], values[static_cast<std::size_t>(first_free + j + 1) * n + i]);
      values[static_cast<std::size_t>(first_free + j) * n + i] = x;
    }
  }
}

}  // namespace tutrace::detail
