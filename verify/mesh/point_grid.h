// A uniform bucket grid over mesh vertices, used to find the candidates of a range query
// (vertices that may lie in a diametral disc, on a boundary edge, ...) without O(n^2).
//
// The grid only nominates candidates; the decision is always the exact test afterwards.
// What matters is that it never MISSES one, and that holds without any error analysis of
// the cell arithmetic: the cell of a coordinate, clamp(floor((x - x0) * inv_h)), is a
// composition of monotone floating-point operations, so x <= X implies cell(x) <= cell(X).
// Hence every vertex whose coordinates lie in a query box [xlo, xhi] x [ylo, yhi] sits in
// a cell between cell(xlo) and cell(xhi) (and likewise in y), whatever the rounding. The
// only obligation left is on the caller: the query box must contain the exact region,
// which conservative_disc_box() below guarantees for diametral discs.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "engine/core/pslg.h"

namespace drlab::verify {

class PointGrid {
 public:
  // Buckets the points p[i] with include[i] != 0 (all coordinates finite).
  PointGrid(const std::vector<Point2>& p, const std::vector<std::uint8_t>& include) {
    std::size_t count = 0;
    double xmin = std::numeric_limits<double>::infinity(), ymin = xmin;
    double xmax = -xmin, ymax = -xmin;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!include[i]) continue;
      ++count;
      xmin = std::min(xmin, p[i].x);
      xmax = std::max(xmax, p[i].x);
      ymin = std::min(ymin, p[i].y);
      ymax = std::max(ymax, p[i].y);
    }
    if (count == 0) {
      xmin = xmax = ymin = ymax = 0.0;
    }
    x0_ = xmin;
    y0_ = ymin;
    // About one point per cell, cells roughly square.
    const double w = xmax - xmin, h = ymax - ymin;
    const double cells = std::max<double>(1.0, static_cast<double>(count));
    double nx = 1.0, ny = 1.0;
    if (w > 0 && h > 0 && std::isfinite(w) && std::isfinite(h)) {
      nx = std::ceil(std::sqrt(cells * w / h));
      ny = std::ceil(cells / nx);
    } else if (w > 0 && std::isfinite(w)) {
      nx = cells;
    } else if (h > 0 && std::isfinite(h)) {
      ny = cells;
    }
    nx_ = static_cast<int>(std::clamp(nx, 1.0, 4096.0 * 4096.0));
    ny_ = static_cast<int>(std::clamp(ny, 1.0, 4096.0 * 4096.0));
    if (static_cast<double>(nx_) * ny_ > 4.0 * cells + 16) {
      // A very elongated box: cap the product, keeping the grid usable.
      if (nx_ > ny_) nx_ = static_cast<int>(std::max(1.0, 4.0 * cells / ny_));
      else ny_ = static_cast<int>(std::max(1.0, 4.0 * cells / nx_));
    }
    inv_hx_ = (w > 0 && std::isfinite(w)) ? nx_ / w : 0.0;
    inv_hy_ = (h > 0 && std::isfinite(h)) ? ny_ / h : 0.0;

    const std::size_t ncell = static_cast<std::size_t>(nx_) * ny_;
    start_.assign(ncell + 1, 0);
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (include[i]) ++start_[cell(p[i].x, p[i].y) + 1];
    }
    for (std::size_t c = 0; c < ncell; ++c) start_[c + 1] += start_[c];
    items_.resize(count);
    std::vector<Index> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (include[i]) items_[fill[cell(p[i].x, p[i].y)]++] = static_cast<Index>(i);
    }
  }

  // Calls f(i) for every bucketed point that may lie in the box (a superset).
  template <class F>
  void for_each_in_box(double xlo, double xhi, double ylo, double yhi, F&& f) const {
    const int cx0 = cx(xlo), cx1 = cx(xhi), cy0 = cy(ylo), cy1 = cy(yhi);
    for (int j = cy0; j <= cy1; ++j) {
      for (int i = cx0; i <= cx1; ++i) {
        const std::size_t c = static_cast<std::size_t>(j) * nx_ + i;
        for (std::size_t k = start_[c]; k < start_[c + 1]; ++k) f(items_[k]);
      }
    }
  }

 private:
  // Monotone in x (see the file comment); NaN cannot occur for finite inputs, and an
  // overflow to +-inf is clamped like any other out-of-range value.
  [[nodiscard]] int cx(double x) const { return axis(x, x0_, inv_hx_, nx_); }
  [[nodiscard]] int cy(double y) const { return axis(y, y0_, inv_hy_, ny_); }
  static int axis(double x, double x0, double inv_h, int n) {
    const double f = std::floor((x - x0) * inv_h);
    if (!(f > 0)) return 0;  // also catches the 0 * inf = NaN of a degenerate axis
    if (f >= n - 1) return n - 1;
    return static_cast<int>(f);
  }
  [[nodiscard]] std::size_t cell(double x, double y) const {
    return static_cast<std::size_t>(cy(y)) * nx_ + cx(x);
  }

  double x0_ = 0, y0_ = 0, inv_hx_ = 0, inv_hy_ = 0;
  int nx_ = 1, ny_ = 1;
  std::vector<std::size_t> start_;
  std::vector<Index> items_;
};

// A box that certainly contains the closed disc with diameter ab. The disc's x-extent is
// cx +- r with r = |ab| / 2 <= (|dx| + |dy|) / 2, so [min(ax, bx) - |dy|/2, max(ax, bx) +
// |dy|/2] contains it (and symmetrically in y). The half-extents are inflated by a
// relative 1e-9 plus a few units in the last place so that rounding of dy and of the final
// sums can only make the box larger.
struct Box {
  double xlo, xhi, ylo, yhi;
};
inline Box conservative_disc_box(const Point2& a, const Point2& b) {
  const double inf = std::numeric_limits<double>::infinity();
  const auto grow = [](double half) {
    return std::nextafter(half * (0.5 + 1e-9), std::numeric_limits<double>::infinity()) +
           4 * std::numeric_limits<double>::denorm_min();
  };
  const double mx = grow(std::abs(a.y - b.y));
  const double my = grow(std::abs(a.x - b.x));
  return Box{std::nextafter(std::min(a.x, b.x) - mx, -inf), std::nextafter(std::max(a.x, b.x) + mx, inf),
             std::nextafter(std::min(a.y, b.y) - my, -inf), std::nextafter(std::max(a.y, b.y) + my, inf)};
}
// The bounding box of segment ab: exact (no arithmetic), contains the closed segment.
inline Box segment_box(const Point2& a, const Point2& b) {
  return Box{std::min(a.x, b.x), std::max(a.x, b.x), std::min(a.y, b.y), std::max(a.y, b.y)};
}

}  // namespace drlab::verify
