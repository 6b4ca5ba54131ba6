#include "verify/lfs/integrals.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <iterator>
#include <limits>
#include <queue>
#include <stdexcept>

#include "verify/mesh/input_domain.h"
#include "verify/lfs/outward.h"
#include "verify/lfs/rtree.h"

namespace drlab::verify {

namespace {

namespace bg = rtree::bg;
namespace bgi = rtree::bgi;
using rtree::BBox;
using rtree::BPoint;

using outward::down;
using outward::kInf;
using outward::up;

struct Enc {
  double lo, hi;
};

Enc enc_sqrt(const Rational& r) {
  const auto [lo, hi] = sqrt_enclosure(r);
  return {lo, hi};
}

// 2 ln(1 + x) for x >= 0, as a lower or an upper bound: glibc documents its log1p within
// 1-2 ulps; three ulps outward each way.
double two_log1p_down(double x) {
  double v = std::log1p(x);
  for (int i = 0; i < 3; ++i) v = down(v);
  return std::max(0.0, down(2 * v));
}
double two_log1p_up(double x) {
  if (!std::isfinite(x)) return kInf;
  double v = std::log1p(x);
  for (int i = 0; i < 3; ++i) v = up(v);
  return up(2 * v);
}

bool deadline_passed(const IntegralOptions& o) {
  return o.deadline && std::chrono::steady_clock::now() >= *o.deadline;
}

// The sum of many bounds, rounded outward at every step (recomputed over all leaves at the
// end, so the certificate never depends on a running sum that subtracted).
template <typename Items, typename Lower, typename Upper>
Enc outward_sum(const Items& items, Lower lower, Upper upper) {
  Enc s{0, 0};
  for (const auto& it : items) {
    if (!it.alive) continue;
    s.lo = down(s.lo + lower(it));
    s.hi = upper(it) == kInf || s.hi == kInf ? kInf : up(s.hi + upper(it));
  }
  s.lo = std::max(0.0, s.lo);
  return s;
}

// --- The area integral ------------------------------------------------------------------

using SegEntry = std::pair<BBox, Index>;
using SegTree = bgi::rtree<SegEntry, bgi::rstar<16>>;

// The closed segment ab meets the closed box: the separating axes of a segment and a box are
// x, y and the segment's normal (all four corners strictly on one side of the line).
bool segment_meets_box(const Point2& a, const Point2& b, double x0, double y0, double x1, double y1) {
  if (std::max(a.x, b.x) < x0 || std::min(a.x, b.x) > x1 || std::max(a.y, b.y) < y0 || std::min(a.y, b.y) > y1)
    return false;
  const int s0 = exact::orient(a, b, {x0, y0});
  const int s1 = exact::orient(a, b, {x1, y0});
  const int s2 = exact::orient(a, b, {x1, y1});
  const int s3 = exact::orient(a, b, {x0, y1});
  return !((s0 > 0 && s1 > 0 && s2 > 0 && s3 > 0) || (s0 < 0 && s1 < 0 && s2 < 0 && s3 < 0));
}

enum class Where { Inside, Mixed };

struct Cell {
  double x0, y0, x1, y1;
  Where where;
  double lower = 0, upper = 0;
  double lfs_hi = 0;  // an upper bound of lfs at the center
  bool alive = true;
};

class AreaIntegrator {
 public:
  AreaIntegrator(const Pslg& in, const LfsIndex& lfs, const IntegralOptions& o) : in_(in), lfs_(lfs), o_(o) {
    const InputDomain d = build_input_domain(in);
    if (!d.problems.empty()) throw std::invalid_argument("the input is not a valid PSLG: " + d.problems.front());
    const auto inside = [&](int face) { return face >= 0 && d.faces[static_cast<std::size_t>(face)].in_domain; };
    std::vector<SegEntry> entries;
    for (Index s = 0; s < d.segments.size(); ++s) {
      const auto& seg = d.segments[s];
      if (!seg.usable || inside(seg.left_face) == inside(seg.right_face)) continue;
      boundary_.emplace_back(seg.a, seg.b);
      entries.emplace_back(rtree::box_of(in.points[seg.a], in.points[seg.b]), boundary_.size() - 1);
    }
    tree_ = SegTree(entries.begin(), entries.end());
    any_domain_ = d.domain_area2 > 0;
  }

  // Refines until the interval's relative gap is at most `gap`, or `decided` says the caller
  // has what it needs, or a budget ends it; a later call continues from the same cells.
  CertifiedIntegral refine(double gap, const std::function<bool(const CertifiedIntegral&)>& decided) {
    const auto t0 = std::chrono::steady_clock::now();
    gap_ = gap;
    if (!started_) {
      started_ = true;
      if (!any_domain_ || in_.points.empty()) stopped_ = "converged";  // Ω is empty: the integral is 0, exactly
      else start();
    }
    const auto result = [&](const Enc& s) {
      CertifiedIntegral out;
      out.lower = s.lo;
      out.upper = s.hi;
      out.cells = alive_;
      out.lfs_queries = queries_;
      out.status = stopped_.empty() ? "converged" : stopped_;
      return out;
    };
    std::size_t iterations = 0;
    next_check_ = 0;  // a recount on entry: the gap or the verdict may already be met
    while (stopped_.empty() && !heap_.empty()) {
      if (++iterations % 256 == 0 && deadline_passed(o_)) {
        stopped_ = "time-budget";
        break;
      }
      // The running sums add and subtract bounds of very different sizes (a cell's first
      // upper bound can be 1e30 where lfs(c) barely exceeds its radius), so they drift: they
      // only say when to recount, and are reset to the certified sum at every recount (at
      // most every 1.5% of growth, so the O(cells) recount costs O(1) per cell).
      if (alive_ >= next_check_) {
        const Enc s = certified_sum();
        if (s.hi != kInf && s.hi - s.lo <= gap_ * s.lo) break;
        if (decided && decided(result(s))) {
          CertifiedIntegral out = result(s);
          out.status = "decided";
          seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          out.seconds = seconds_;
          return out;
        }
        resync(s);
        next_check_ = alive_ + alive_ / 64 + 1;
      } else if (approx_done()) {
        next_check_ = alive_;  // recount now
        continue;
      }
      if (alive_ >= o_.max_cells) {
        stopped_ = "cell-budget";
        break;
      }
      const auto [g, id] = heap_.top();
      heap_.pop();
      if (!split(id)) {
        stopped_ = "precision";
        break;
      }
    }
    CertifiedIntegral out = result(certified_sum());
    seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out.seconds = seconds_;
    return out;
  }

 private:
  void start() {
    double x0 = kInf, y0 = kInf, x1 = -kInf, y1 = -kInf;
    for (const auto& [a, b] : boundary_) {
      for (const Point2& p : {in_.points[a], in_.points[b]}) {
        x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
      }
    }
    // Ω lies within the box of its boundary. A square root cell keeps the cells square.
    const double side = std::max(x1 - x0, y1 - y0);
    add(Cell{x0, y0, up(x0 + side), up(y0 + side), Where::Mixed});
  }
  bool approx_done() const { return infinite_ == 0 && sum_upper_ - sum_lower_ <= gap_ * sum_lower_; }
  Enc certified_sum() const {
    return outward_sum(cells_, [](const Cell& c) { return c.lower; }, [](const Cell& c) { return c.upper; });
  }
  void resync(const Enc& s) {
    sum_lower_ = s.lo;
    sum_upper_ = s.hi == kInf ? 0 : s.hi;
  }

  // Bounds of ∫ lfs⁻² over the cell from lfs at its center (Lipschitz), summed over a 4x4
  // grid of pieces with each piece's own farthest distance from the center.
  void bound(Cell& c, double r_start) {
    const Point2 ctr{c.x0 + (c.x1 - c.x0) / 2, c.y0 + (c.y1 - c.y0) / 2};
    ++queries_;
    const auto [llo, lhi] = lfs_.enclose_lfs(ctr, r_start);
    c.lfs_hi = lhi;
    const Enc l{llo, lhi};
    double gx[5], gy[5];
    for (int i = 0; i <= 4; ++i) {
      gx[i] = i == 0 ? c.x0 : i == 4 ? c.x1 : c.x0 + (c.x1 - c.x0) * (i / 4.0);
      gy[i] = i == 0 ? c.y0 : i == 4 ? c.y1 : c.y0 + (c.y1 - c.y0) * (i / 4.0);
    }
    double lower = 0, upper = 0;
    for (int i = 0; i < 4; ++i) {
      const double dx = up(std::max(std::abs(gx[i] - ctr.x), std::abs(gx[i + 1] - ctr.x)));
      const double wx_lo = down(gx[i + 1] - gx[i]), wx_hi = up(gx[i + 1] - gx[i]);
      for (int j = 0; j < 4; ++j) {
        const double dy = up(std::max(std::abs(gy[j] - ctr.y), std::abs(gy[j + 1] - ctr.y)));
        const double r = up(std::sqrt(up(up(dx * dx) + up(dy * dy))));
        const double wy_lo = down(gy[j + 1] - gy[j]), wy_hi = up(gy[j + 1] - gy[j]);
        const double area_lo = std::max(0.0, down(wx_lo * wy_lo)), area_hi = up(wx_hi * wy_hi);
        const double far = up(l.hi + r);
        lower = down(lower + down(area_lo / up(far * far)));
        const double near = down(l.lo - r);
        upper = near > 0 && upper != kInf ? up(upper + up(area_hi / down(near * near))) : kInf;
      }
    }
    c.lower = c.where == Where::Inside ? std::max(0.0, lower) : 0.0;
    c.upper = upper;
  }

  void add(Cell c, double r_start = 0) {
    bound(c, r_start);
    if (c.upper == kInf) ++infinite_;
    else sum_upper_ += c.upper;
    sum_lower_ += c.lower;
    cells_.push_back(c);
    ++alive_;
    heap_.emplace(c.upper == kInf ? kInf : c.upper - c.lower, cells_.size() - 1);
  }

  Where classify(double x0, double y0, double x1, double y1, bool& outside) const {
    outside = false;
    std::vector<SegEntry> hits;
    tree_.query(bgi::intersects(BBox(BPoint(x0, y0), BPoint(x1, y1))), std::back_inserter(hits));
    for (const auto& h : hits) {
      const auto& [a, b] = boundary_[h.second];
      if (segment_meets_box(in_.points[a], in_.points[b], x0, y0, x1, y1)) return Where::Mixed;
    }
    // No boundary segment meets the closed cell: all of it is on one side of ∂Ω, the side of
    // its center, found by the parity of ∂Ω's crossings of the ray to +x (Sunday's rule,
    // exact orientation; the center is on no boundary segment).
    const Point2 p{x0 + (x1 - x0) / 2, y0 + (y1 - y0) / 2};
    hits.clear();
    tree_.query(bgi::intersects(BBox(BPoint(p.x, p.y), BPoint(std::numeric_limits<double>::max(), p.y))),
                std::back_inserter(hits));
    bool odd = false;
    for (const auto& h : hits) {
      const Point2& a = in_.points[boundary_[h.second].first];
      const Point2& b = in_.points[boundary_[h.second].second];
      const bool upward = a.y <= p.y && b.y > p.y;
      const bool downward = a.y > p.y && b.y <= p.y;
      if (!upward && !downward) continue;
      const int o = exact::orient(a, b, p);
      if ((upward && o > 0) || (downward && o < 0)) odd = !odd;
    }
    outside = !odd;
    return Where::Inside;
  }

  bool split(std::size_t id) {
    const Cell parent = cells_[id];
    const double mx = parent.x0 + (parent.x1 - parent.x0) / 2, my = parent.y0 + (parent.y1 - parent.y0) / 2;
    if (!(parent.x0 < mx && mx < parent.x1 && parent.y0 < my && my < parent.y1)) return false;
    cells_[id].alive = false;
    --alive_;
    if (parent.upper == kInf) --infinite_;
    else sum_upper_ -= parent.upper;
    sum_lower_ -= parent.lower;
    const double xs[3] = {parent.x0, mx, parent.x1}, ys[3] = {parent.y0, my, parent.y1};
    // lfs at a child's center is at most the parent's plus the distance between the centers,
    // a quarter of the parent's diagonal, at most (w + h) / 4 (rounded up).
    const double r_start =
        up(parent.lfs_hi + up(up(up(parent.x1 - parent.x0) + up(parent.y1 - parent.y0)) * 0.25));
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) {
        Cell c{xs[i], ys[j], xs[i + 1], ys[j + 1], Where::Inside};
        if (parent.where == Where::Mixed) {
          bool outside = false;
          c.where = classify(c.x0, c.y0, c.x1, c.y1, outside);
          if (outside) continue;  // wholly outside Ω: contributes exactly 0
        }
        add(c, r_start);
      }
    }
    return true;
  }

  const Pslg& in_;
  const LfsIndex& lfs_;
  const IntegralOptions o_;
  double gap_ = 0;
  bool started_ = false;
  std::string stopped_;  // empty while refinement can go on; else the final status
  double seconds_ = 0;   // over all calls
  std::vector<std::pair<Index, Index>> boundary_;  // segments of ∂Ω (one side in, one out)
  SegTree tree_;
  bool any_domain_ = false;
  std::vector<Cell> cells_;
  std::priority_queue<std::pair<double, std::size_t>> heap_;
  std::size_t alive_ = 0, infinite_ = 0, queries_ = 0, next_check_ = 0;
  double sum_lower_ = 0, sum_upper_ = 0;
};

// --- One-dimensional integrals ------------------------------------------------------------

struct Piece {
  double t0, t1;
  double lower = 0, upper = 0;
  bool alive = true;
};

}  // namespace

struct AreaIntegral::State {
  AreaIntegrator integrator;
};

AreaIntegral::AreaIntegral(const Pslg& input, const LfsIndex& lfs, IntegralOptions options)
    : state_(std::make_unique<State>(State{AreaIntegrator(input, lfs, options)})) {}
AreaIntegral::~AreaIntegral() = default;

const CertifiedIntegral& AreaIntegral::refine(double gap, const Decided& decided) {
  result_ = state_->integrator.refine(gap, decided);
  return result_;
}

CertifiedIntegral integrate_area_lfs_inverse_squared(const Pslg& input, const LfsIndex& lfs,
                                                     const IntegralOptions& options) {
  return AreaIntegral(input, lfs, options).refine(options.gap);
}

std::pair<double, double> sqrt_enclosure(const Rational& r) {
  // r to double is within an ulp (mpq_get_d truncates), sqrt within half an ulp.
  const double d = r.convert_to<double>();
  const outward::Interval s = outward::sqrt({std::max(0.0, down(d)), up(d)});
  return {s.lo, s.hi};
}

CertifiedIntegral integrate_lipschitz_1d(const Point2& a, const Point2& b, const Enclosure& fenc,
                                         const IntegralOptions& o, std::size_t* budget) {
  const auto t0 = std::chrono::steady_clock::now();
  CertifiedIntegral out;
  Rational len2;
  exact::squared_distance(a, b, len2);
  const Enc len = enc_sqrt(len2);
  const Rational ax(a.x), ay(a.y), dx = Rational(b.x) - ax, dy = Rational(b.y) - ay;
  std::vector<Piece> pieces;
  std::priority_queue<std::pair<double, std::size_t>> heap;
  std::size_t alive = 0, infinite = 0, next_check = 0;
  double sum_lower = 0, sum_upper = 0;
  Rational xe, ye, ex, ey, delta2;
  // A piece [t0, t1] of the parameter: its exact midpoint x_e, the double x_r nearest it,
  // f(x_r) exactly, and f within δ + u of f(x_r) at distance u from x_e along the segment.
  const auto bound = [&](Piece& p) {
    const double tm = p.t0 + (p.t1 - p.t0) / 2;  // dyadic: exact
    xe = ax + dx * tm;
    ye = ay + dy * tm;
    const Point2 xr{xe.convert_to<double>(), ye.convert_to<double>()};
    ex = Rational(xr.x) - xe;
    ey = Rational(xr.y) - ye;
    delta2 = ex * ex + ey * ey;
    const double delta = enc_sqrt(delta2).hi;
    const auto [flo, fhi] = fenc(xr);
    ++out.lfs_queries;
    const Enc f{flo, fhi};
    const double half = (p.t1 - p.t0) / 2;  // exact
    const double w_lo = std::max(0.0, down(half * len.lo)), w_hi = up(half * len.hi);
    // lower: ∫_{-w}^{w} du / (f + δ + |u|) = 2 ln(1 + w / (f + δ)).
    p.lower = two_log1p_down(down(w_lo / up(up(f.hi + delta))));
    // upper: ∫_{-w}^{w} du / (f - δ - |u|) = 2 ln(1 + w / (f - δ - w)), when f - δ > w.
    const double rest = down(down(f.lo - delta) - w_hi);
    p.upper = rest > 0 ? two_log1p_up(up(w_hi / rest)) : kInf;
  };
  const auto add = [&](Piece p) {
    bound(p);
    if (p.upper == kInf) ++infinite;
    else sum_upper += p.upper;
    sum_lower += p.lower;
    pieces.push_back(p);
    ++alive;
    if (budget) --*budget;
    heap.emplace(p.upper == kInf ? kInf : p.upper - p.lower, pieces.size() - 1);
  };
  const auto certified = [&] {
    return outward_sum(pieces, [](const Piece& p) { return p.lower; }, [](const Piece& p) { return p.upper; });
  };
  if (budget && *budget == 0) {
    out.status = "cell-budget";
    out.upper = kInf;
    return out;
  }
  add(Piece{0.0, 1.0});
  while (!heap.empty()) {
    // Every piece costs an lfs query, microseconds to milliseconds on a large input: the clock
    // is read at each (every 256th let a segment that needs fewer pieces run past the limit).
    if (deadline_passed(o)) {
      out.status = "time-budget";
      break;
    }
    // As in the area integral: the running sums drift, so they only say when to recount.
    if (alive >= next_check || (infinite == 0 && sum_upper - sum_lower <= o.gap * sum_lower)) {
      const Enc s = certified();
      if (s.hi != kInf && s.hi - s.lo <= o.gap * s.lo) break;
      sum_lower = s.lo;
      sum_upper = s.hi == kInf ? 0 : s.hi;
      next_check = alive + alive / 64 + 1;
    }
    if (budget && *budget < 2) {
      out.status = "cell-budget";
      break;
    }
    const std::size_t id = heap.top().second;
    heap.pop();
    const Piece parent = pieces[id];
    const double tm = parent.t0 + (parent.t1 - parent.t0) / 2;
    if (!(parent.t0 < tm && tm < parent.t1)) {
      out.status = "precision";
      break;
    }
    pieces[id].alive = false;
    --alive;
    if (budget) ++*budget;
    if (parent.upper == kInf) --infinite;
    else sum_upper -= parent.upper;
    sum_lower -= parent.lower;
    add(Piece{parent.t0, tm});
    add(Piece{tm, parent.t1});
  }
  const Enc s = certified();
  out.lower = s.lo;
  out.upper = s.hi;
  out.cells = alive;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

SegmentIntegrals integrate_segments_lfs_inverse(const Pslg& input, const LfsIndex& lfs, const IntegralOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  SegmentIntegrals out;
  std::size_t budget = o.max_pieces;
  const Enclosure f = [&](const Point2& x) { return lfs.enclose_lfs(x); };
  Enc total{0, 0};
  for (const Segment& s : input.segments) {
    // At the deadline, the segments not begun are not reached: [0, inf], status time-budget.
    if (deadline_passed(o)) {
      CertifiedIntegral r;
      r.upper = kInf;
      r.status = "time-budget";
      total.hi = kInf;
      if (out.total.converged()) out.total.status = r.status;
      ++out.not_reached;
      out.per_segment.push_back(std::move(r));
      continue;
    }
    CertifiedIntegral r = integrate_lipschitz_1d(input.points[s.a], input.points[s.b], f, o, &budget);
    total.lo = down(total.lo + r.lower);
    total.hi = r.upper == kInf || total.hi == kInf ? kInf : up(total.hi + r.upper);
    out.total.cells += r.cells;
    out.total.lfs_queries += r.lfs_queries;
    if (!r.converged() && out.total.converged()) out.total.status = r.status;
    out.per_segment.push_back(std::move(r));
  }
  out.total.lower = std::max(0.0, total.lo);
  out.total.upper = total.hi;
  out.total.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace drlab::verify
