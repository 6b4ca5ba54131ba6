// Input assumptions of the thesis, classified exactly (see assumptions.h for the rewriting
// of each condition into rational sign tests).
#include "verify/hypotheses/assumptions.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <utility>

#include "verify/exact.h"

namespace drlab::verify {
namespace {

using nlohmann::json;

// Thesis line numbers (shared/thesis/delaunay-refinement-algorithms.md) of what is cited.
constexpr int kLine221 = 199, kLine321 = 527, kLine333 = 691, kLine541 = 1173;

bool finite(const Point2& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// Lexicographic order of points: along a line it is the order of the points on it.
bool lex_less(const Point2& a, const Point2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

long double ld(const Rational& r) { return static_cast<long double>(exact::approx(r)); }

// The angle in [0, pi] between the directions u = b - a and v = c - a, in degrees (a reading).
double degrees(const Rational& dot, const Rational& cross) {
  return static_cast<double>(std::atan2(std::fabs(ld(cross)), ld(dot)) * 180.0L / std::numbers::pi_v<long double>);
}

// An incident segment at a vertex: the segment and the point at its other end.
struct Spoke {
  Index segment;
  Index other;
};

// The pair quantities of two spokes u, v at vertex x: dot, cross (u x v) and the squared
// lengths, all exact.
struct Pair {
  Rational dot, cross, lu, lv;
  Rational prod() const { return lu * lv; }
};

Pair pair_of(const Pslg& g, Index x, const Spoke& s, const Spoke& t) {
  Pair p;
  exact::dot(g.points[x], g.points[s.other], g.points[t.other], p.dot);
  exact::cross(g.points[x], g.points[s.other], g.points[t.other], p.cross);
  exact::squared_distance(g.points[x], g.points[s.other], p.lu);
  exact::squared_distance(g.points[x], g.points[t.other], p.lv);
  return p;
}

// The signs of the pair's cross and dot products, from the filtered exact predicates (no
// rationals): what the classification asks of most pairs before, if ever, it needs their values.
int cross_sign(const Pslg& g, Index x, const Spoke& s, const Spoke& t) {
  return exact::orient(g.points[x], g.points[s.other], g.points[t.other]);
}
int dot_sign(const Pslg& g, Index x, const Spoke& s, const Spoke& t) {
  return exact::dot_sign(g.points[x], g.points[s.other], g.points[x], g.points[t.other]);
}

// |S1|^2 / |S2|^2 in double, within a relative 2^-49 of the exact ratio, or NaN where that is not
// guaranteed: each coordinate difference is rounded once (relative error <= 2^-53), its square
// and the sum of two once more each, so each squared length is within (1 + 2^-53)^4 - 1 < 2^-50.8
// of its exact value, and their quotient, rounded once more, within 2^-49.5 (underflow and
// overflow excluded by the range tests).
double approx_ratio(const Pslg& g, Index x, const Spoke& s, const Spoke& t) {
  const Point2 &c = g.points[x], &p = g.points[s.other], &q = g.points[t.other];
  const double ux = p.x - c.x, uy = p.y - c.y, vx = q.x - c.x, vy = q.y - c.y;
  const double lu = ux * ux + uy * uy, lv = vx * vx + vy * vy;
  if (!(lu >= 0x1p-900 && lu <= 0x1p900 && lv >= 0x1p-900 && lv <= 0x1p900)) return std::nan("");
  const double r = lu / lv;
  return std::isnormal(r) ? r : std::nan("");  // a quotient that overflowed or lost bits: not guaranteed
}
// Relative error of approx_ratio, with room.
constexpr double kRatioError = 0x1p-48;
// Whether r, within a relative kRatioError of an exact ratio, may be a power of 4 (the exact
// ratio 4^k): false means surely not. 4^k lies within that error of r only if r / 4^k is in
// [1 - 2 kRatioError, 1 + 2 kRatioError]; the nearest candidates are 4^k with k = round(log4 r).
bool may_be_power_of_4(double r) {
  const int e = std::ilogb(r);  // r in [2^e, 2^(e+1))
  for (int k2 : {e - (e & 1), e + 2 - (e & 1)}) {  // the powers of 4 at or below r and above
    const double q = std::ldexp(r, -k2);
    if (std::fabs(q - 1) <= 2 * kRatioError) return true;
  }
  return false;
}
// Assumption 5.4.1's reading of a pair, the distance of log2(|S1|/|S2|) from the nearest integer,
// from the approximate ratio: within 1e-12 of the one the exact ratio gives (log2 moves a
// relative 2^-48 by 2^-48 / ln 2 < 6e-15, halved; the roundings of log2 and the sum are below
// 1e-15), so a pair whose approximate reading plus kDevMargin is below the largest exact reading
// so far cannot be the largest.
constexpr long double kDevMargin = 1e-9L;
long double approx_deviation(double r) {
  const long double l = 0.5L * std::log2(static_cast<long double>(r));
  return std::fabs(l - std::round(l));
}

// angle(p) >= the angle with cos^2 = 1/m (m = 2: pi/4, m = 4: pi/3), both in [0, pi].
bool angle_at_least(const Pair& p, int m) { return p.dot <= 0 || m * p.dot * p.dot <= p.prod(); }

// Whether the (unsigned, in [0, pi]) angle of a is smaller than that of b.
bool angle_less(const Pair& a, const Pair& b) {
  const int sa = a.dot.sign(), sb = b.dot.sign();
  if (sa != sb) return sa > sb;  // larger cosine, smaller angle
  const Rational l = a.dot * a.dot * b.prod(), r = b.dot * b.dot * a.prod();
  return sa >= 0 ? l > r : l < r;
}

// The essential ratio of Definition 3.3.1, squared: xi2 = r / 4^j in [1, 4), r = |S1|^2/|S2|^2.
struct Essential {
  Rational xi2;
  long j = 0;
};

Rational pow4(long j) {
  Integer one = 1;
  Integer p = one << static_cast<unsigned>(2 * std::labs(j));
  return j >= 0 ? Rational(p) : Rational(Integer(1), p);
}

Essential essential(const Rational& r) {
  const long e = static_cast<long>(boost::multiprecision::msb(boost::multiprecision::numerator(r))) -
                 static_cast<long>(boost::multiprecision::msb(boost::multiprecision::denominator(r)));
  Essential out;
  out.j = (e >= 0 ? e : e - 1) / 2;  // within one of the answer; fixed below
  out.xi2 = r / pow4(out.j);
  while (out.xi2 >= 4) { out.xi2 /= 4; ++out.j; }
  while (out.xi2 < 1) { out.xi2 *= 4; --out.j; }
  return out;
}

struct Vertex {
  std::vector<Spoke> spokes;  // counter-clockwise, exactly
};

class Classifier {
 public:
  explicit Classifier(const Pslg& g) : g_(g), base_(g.first_index) { build(); }

  json run() {
    json out;
    theta_star(out);
    json a221 = assumption_221();
    const bool ok221 = a221["holds"].get<bool>();
    json a321 = assumption_321(ok221);
    json a333 = assumption_333(ok221);
    json a541 = assumption_541(ok221);
    out["assumptions"] = json::array({a221, a321, a333, a541});
    out["theorems"] = theorems(ok221, a321["holds"].get<bool>(), a333["holds"].get<bool>(), a541["holds"].get<bool>());
    return out;
  }

 private:
  const Pslg& g_;
  const long base_;
  std::vector<bool> valid_;      // per segment: endpoints in range, finite, distinct positions
  std::vector<Vertex> vertex_;
  std::optional<Pair> min_pair_;
  json min_witness_;

  long vid(Index v) const { return static_cast<long>(v) + base_; }
  long sid(Index s) const { return static_cast<long>(s) + base_; }

  void build() {
    const std::size_t n = g_.points.size();
    vertex_.assign(n, {});
    valid_.assign(g_.segments.size(), false);
    for (Index s = 0; s < g_.segments.size(); ++s) {
      const Segment& seg = g_.segments[s];
      if (seg.a >= n || seg.b >= n) continue;
      const Point2 &a = g_.points[seg.a], &b = g_.points[seg.b];
      if (!finite(a) || !finite(b) || a == b) continue;
      valid_[s] = true;
      vertex_[seg.a].spokes.push_back({s, seg.b});
      vertex_[seg.b].spokes.push_back({s, seg.a});
    }
    // Counter-clockwise order around each vertex, starting at direction (1, 0): upper half
    // plane first, then by the exact orientation.
    for (Index x = 0; x < n; ++x) {
      const Point2& c = g_.points[x];
      auto& sp = vertex_[x].spokes;
      std::sort(sp.begin(), sp.end(), [&](const Spoke& s, const Spoke& t) {
        const Point2 &p = g_.points[s.other], &q = g_.points[t.other];
        const bool us = exact::upper_half(c, p), ut = exact::upper_half(c, q);
        if (us != ut) return us;
        const int o = exact::orient(c, p, q);
        if (o != 0) return o > 0;
        return s.segment < t.segment;  // same direction (an invalid PSLG): any fixed order
      });
    }
  }

  // The consecutive pairs (S_i, S_{i+1}) around vertex x: k of them for k >= 3, one for
  // k = 2 (the same two segments either way round), none for k < 2.
  template <class F>
  void for_consecutive(Index x, F&& f) const {
    const auto& sp = vertex_[x].spokes;
    const std::size_t k = sp.size();
    if (k < 2) return;
    const std::size_t count = k == 2 ? 1 : k;
    for (std::size_t i = 0; i < count; ++i) f(sp[i], sp[(i + 1) % k]);
  }

  // The angle between two spokes at x in double, within kAngleError radians of the exact
  // angle, or NaN where that is not guaranteed. Why the bound holds: with u = s - x, v = t - x,
  // each coordinate difference is rounded once (relative error <= 2^-53), each product and
  // the sum once more, so dot and cross are each within 3 * 2^-53 (|ux vx| + |uy vy|) <= 5 *
  // 2^-53 |u||v| of their exact values (plus underflow, excluded by requiring |u|^2, |v|^2
  // in [2^-900, 2^900]); moving (dot, cross) by at most d moves atan2's angle by at most
  // d / |(dot, cross)| = d / (|u||v|), so 5 * 2^-53 ≈ 5.6e-16, and atan2 adds its own ~1 ulp
  // of a result below 4 (4.4e-16). 1e-12 is far above both.
  static constexpr double kAngleError = 1e-12;
  double approx_angle(Index x, const Spoke& s, const Spoke& t) const {
    const Point2 &c = g_.points[x], &p = g_.points[s.other], &q = g_.points[t.other];
    const double ux = p.x - c.x, uy = p.y - c.y, vx = q.x - c.x, vy = q.y - c.y;
    const double lu = ux * ux + uy * uy, lv = vx * vx + vy * vy;
    if (!(lu >= 0x1p-900 && lu <= 0x1p900 && lv >= 0x1p-900 && lv <= 0x1p900)) return std::nan("");
    return std::atan2(std::fabs(ux * vy - uy * vx), ux * vx + uy * vy);
  }

  void theta_star(json& out) {
    std::size_t best_degree = 0;
    Index best_vertex = kNoIndex;
    // The smallest angle in double first: only pairs within twice the error of it (or whose
    // double angle is not guaranteed) can be the exact minimum, and only they are compared
    // exactly, in the same order as a full exact pass, so the answer (and its witness, the
    // first pair attaining it) is the same.
    double min_approx = HUGE_VAL;
    for (Index x = 0; x < vertex_.size(); ++x) {
      for_consecutive(x, [&](const Spoke& s, const Spoke& t) {
        const double a = approx_angle(x, s, t);
        if (a == a) min_approx = std::min(min_approx, a);
      });
    }
    for (Index x = 0; x < vertex_.size(); ++x) {
      if (vertex_[x].spokes.size() > best_degree) { best_degree = vertex_[x].spokes.size(); best_vertex = x; }
      for_consecutive(x, [&](const Spoke& s, const Spoke& t) {
        const double a = approx_angle(x, s, t);
        if (a == a && a > min_approx + 2 * kAngleError) return;  // surely larger than the minimum
        const Pair p = pair_of(g_, x, s, t);
        if (!min_pair_ || angle_less(p, *min_pair_)) {
          min_pair_ = p;
          min_witness_ = {{"vertex", vid(x)}, {"segments", {sid(s.segment), sid(t.segment)}},
                          {"degrees", degrees(p.dot, p.cross)}};
        }
      });
    }
    max_degree_ = best_degree;
    out["theta_star_deg"] = min_pair_ ? min_witness_["degrees"] : json(nullptr);
    // theta* >= 90 degrees, decided exactly: the smallest angle's dot product is <= 0 (its
    // degrees above are a long-double reading, which an angle within 1e-16 of 90 degrees
    // rounds onto 90). No two segments at a vertex: no acute angle, as theta* is read as 90.
    out["theta_star_non_acute"] = min_pair_ ? min_pair_->dot.sign() <= 0 : true;
    out["theta_star"] = min_pair_ ? min_witness_ : json(nullptr);
    out["max_degree"] = {{"degree", best_degree},
                         {"vertex", best_vertex == kNoIndex ? json(nullptr) : json(vid(best_vertex))}};
  }
  std::size_t max_degree_ = 0;

  static json part(const std::string& condition, bool holds, json witness) {
    return {{"condition", condition}, {"holds", holds}, {"witness", std::move(witness)}};
  }
  static json assumption(const std::string& name, int line, const json& parts) {
    bool holds = true;
    for (const auto& p : parts) holds = holds && p["holds"].get<bool>();
    return {{"name", name}, {"line", line}, {"holds", holds}, {"exact", true}, {"parts", parts}};
  }
  static json inherited(bool ok221) {
    return part("Assumption 2.2.1", ok221, nullptr);
  }

  // ---------------------------------------------------------------- Assumption 2.2.1
  json assumption_221() {
    json parts = json::array();
    // (a) both endpoints of every segment are points of P.
    {
      json w = nullptr;
      long bad = 0;
      for (Index s = 0; s < g_.segments.size(); ++s) {
        const Segment& seg = g_.segments[s];
        const bool in = seg.a < g_.points.size() && seg.b < g_.points.size();
        if (in) continue;
        if (bad++ == 0)
          w = {{"segment", sid(s)},
               {"endpoints", {static_cast<long>(seg.a) + base_, static_cast<long>(seg.b) + base_}},
               {"points", g_.points.size()}};
      }
      json p = part("(a) the two endpoints of every segment are in P", bad == 0, w);
      p["violations"] = bad;
      parts.push_back(p);
    }
    // (b) a point of P meets a segment only at an endpoint: no point lies on a segment's
    // relative interior (collinear and strictly between its endpoints, exactly).
    {
      std::vector<Index> order;
      for (Index v = 0; v < g_.points.size(); ++v)
        if (finite(g_.points[v])) order.push_back(v);
      std::sort(order.begin(), order.end(), [&](Index a, Index b) { return lex_less(g_.points[a], g_.points[b]); });
      json w = nullptr;
      long bad = 0;
      for (Index s = 0; s < g_.segments.size(); ++s) {
        if (!valid_[s]) continue;
        const Segment& seg = g_.segments[s];
        Point2 lo = g_.points[seg.a], hi = g_.points[seg.b];
        if (lex_less(hi, lo)) std::swap(lo, hi);
        auto it = std::upper_bound(order.begin(), order.end(), lo,
                                   [&](const Point2& p, Index v) { return lex_less(p, g_.points[v]); });
        for (; it != order.end() && g_.points[*it].x <= hi.x; ++it) {
          const Point2& p = g_.points[*it];
          if (!lex_less(p, hi)) continue;  // strictly between lo and hi in lexicographic order
          const double ylo = std::min(lo.y, hi.y), yhi = std::max(lo.y, hi.y);
          if (p.y < ylo || p.y > yhi) continue;
          if (exact::orient(lo, hi, p) != 0) continue;
          if (bad++ == 0) w = {{"vertex", vid(*it)}, {"segment", sid(s)}};
        }
      }
      json p = part("(b) a point of P meets a segment only at an endpoint", bad == 0, w);
      p["violations"] = bad;
      parts.push_back(p);
    }
    // (c) two segments meet only at their endpoints: no crossing, no overlap, no endpoint of
    // one on the relative interior of the other (exact orientation tests).
    {
      std::vector<Index> order;
      for (Index s = 0; s < g_.segments.size(); ++s)
        if (valid_[s]) order.push_back(s);
      auto xmin = [&](Index s) { return std::min(g_.points[g_.segments[s].a].x, g_.points[g_.segments[s].b].x); };
      auto xmax = [&](Index s) { return std::max(g_.points[g_.segments[s].a].x, g_.points[g_.segments[s].b].x); };
      std::sort(order.begin(), order.end(), [&](Index a, Index b) { return xmin(a) < xmin(b); });
      json w = nullptr;
      long bad = 0;
      for (std::size_t i = 0; i < order.size(); ++i) {
        const Index s = order[i];
        const double right = xmax(s);
        for (std::size_t j = i + 1; j < order.size() && xmin(order[j]) <= right; ++j) {
          const Index t = order[j];
          const std::string how = meet_badly(s, t);
          if (how.empty()) continue;
          if (bad++ == 0) w = {{"segments", {sid(std::min(s, t)), sid(std::max(s, t))}}, {"kind", how}};
        }
      }
      json p = part("(c) two segments meet only at their endpoints", bad == 0, w);
      p["violations"] = bad;
      parts.push_back(p);
    }
    parts.push_back(hull_part());
    return assumption("Assumption 2.2.1", kLine221, parts);
  }

  // How segments s and t meet other than at a common endpoint: "" (they do not), "cross",
  // "overlap" (collinear, sharing more than a point) or "touch" (an endpoint of one on the
  // relative interior of the other).
  std::string meet_badly(Index s, Index t) const {
    const Point2 &a = g_.points[g_.segments[s].a], &b = g_.points[g_.segments[s].b];
    const Point2 &c = g_.points[g_.segments[t].a], &d = g_.points[g_.segments[t].b];
    if (std::max(std::min(a.y, b.y), std::min(c.y, d.y)) > std::min(std::max(a.y, b.y), std::max(c.y, d.y)))
      return "";
    const int o1 = exact::orient(a, b, c), o2 = exact::orient(a, b, d);
    const int o3 = exact::orient(c, d, a), o4 = exact::orient(c, d, b);
    auto lo = [](const Point2& p, const Point2& q) { return lex_less(q, p) ? q : p; };
    auto hi = [](const Point2& p, const Point2& q) { return lex_less(q, p) ? p : q; };
    if (o1 == 0 && o2 == 0) {
      const Point2 l1 = lo(a, b), h1 = hi(a, b), l2 = lo(c, d), h2 = hi(c, d);
      const Point2 l = lex_less(l1, l2) ? l2 : l1, h = lex_less(h1, h2) ? h1 : h2;
      return lex_less(l, h) ? "overlap" : "";
    }
    if (o1 * o2 < 0 && o3 * o4 < 0) return "cross";
    // An endpoint on the other segment's line and strictly inside it.
    auto inside = [&](const Point2& p, const Point2& q, const Point2& r) {
      return lex_less(lo(p, q), r) && lex_less(r, hi(p, q));
    };
    if ((o1 == 0 && inside(a, b, c)) || (o2 == 0 && inside(a, b, d)) || (o3 == 0 && inside(c, d, a)) ||
        (o4 == 0 && inside(c, d, b)))
      return "touch";
    return "";
  }

  // (d) the boundary of the convex hull of P is a union of segments. The boundary points in
  // counter-clockwise order (Andrew's monotone chain, exact orientation, collinear points
  // kept); each gap between consecutive boundary points must lie on a segment whose two
  // endpoints are boundary points on the same hull edge.
  json hull_part() {
    std::vector<Index> pts;
    std::map<std::pair<double, double>, Index> first;  // coordinates -> first point with them
    for (Index v = 0; v < g_.points.size(); ++v) {
      const Point2& p = g_.points[v];
      if (!finite(p)) continue;
      if (first.emplace(std::make_pair(p.x, p.y), v).second) pts.push_back(v);
    }
    std::sort(pts.begin(), pts.end(), [&](Index a, Index b) { return lex_less(g_.points[a], g_.points[b]); });
    const std::string cond = "(d) the boundary of the convex hull of P is a union of segments";
    if (pts.size() < 2) return part(cond, true, nullptr);
    bool collinear = true;
    for (std::size_t i = 2; i < pts.size() && collinear; ++i)
      collinear = exact::orient(g_.points[pts[0]], g_.points[pts[1]], g_.points[pts[i]]) == 0;
    std::vector<Index> cyc;  // boundary points, counter-clockwise (or along the line)
    if (collinear) {
      cyc = pts;
    } else {
      auto chain = [&](auto begin, auto end) {
        std::vector<Index> h;
        for (auto it = begin; it != end; ++it) {
          while (h.size() >= 2 &&
                 exact::orient(g_.points[h[h.size() - 2]], g_.points[h.back()], g_.points[*it]) < 0)
            h.pop_back();
          h.push_back(*it);
        }
        return h;
      };
      std::vector<Index> lower = chain(pts.begin(), pts.end());
      std::vector<Index> upper = chain(pts.rbegin(), pts.rend());
      cyc.assign(lower.begin(), lower.end() - 1);
      cyc.insert(cyc.end(), upper.begin(), upper.end() - 1);
    }
    const std::size_t h = cyc.size();
    const std::size_t gaps = collinear ? h - 1 : h;  // gap i: cyc[i] -> cyc[(i + 1) % h]
    std::map<std::pair<double, double>, std::size_t> pos;
    for (std::size_t i = 0; i < h; ++i) pos[{g_.points[cyc[i]].x, g_.points[cyc[i]].y}] = i;
    std::vector<long> diff(h + 1, 0);  // circular coverage by a difference array
    auto cover = [&](std::size_t from, std::size_t count) {  // gaps from, from+1, ... (count of them)
      if (count == 0) return;
      const std::size_t end = from + count;
      if (end <= h) { ++diff[from]; --diff[end]; }
      else { ++diff[from]; --diff[h]; ++diff[0]; --diff[end - h]; }
    };
    auto P = [&](std::size_t i) -> const Point2& { return g_.points[cyc[i % h]]; };
    for (Index s = 0; s < g_.segments.size(); ++s) {
      if (!valid_[s]) continue;
      const Point2 &a = g_.points[g_.segments[s].a], &b = g_.points[g_.segments[s].b];
      auto ia = pos.find({a.x, a.y}), ib = pos.find({b.x, b.y});
      if (ia == pos.end() || ib == pos.end()) continue;
      std::size_t i = ia->second, j = ib->second;
      if (collinear) {
        if (i > j) std::swap(i, j);
        cover(i, j - i);
        continue;
      }
      // Along the boundary from i forward to j when the points between are on the chord
      // (by convexity it suffices that the first of them is), else from j forward to i.
      auto along = [&](std::size_t from, std::size_t to) {
        const std::size_t count = (to + h - from) % h;
        return count == 1 || exact::orient(P(from), P(to), P(from + 1)) == 0 ? count : 0;
      };
      if (std::size_t c = along(i, j)) cover(i, c);
      else if (std::size_t c2 = along(j, i)) cover(j, c2);
    }
    json w = nullptr;
    long bad = 0;
    long run = 0;
    for (std::size_t i = 0; i < gaps; ++i) {
      run += diff[i];
      if (run > 0) continue;
      if (bad++ == 0) w = {{"uncovered", {vid(cyc[i]), vid(cyc[(i + 1) % h])}}, {"boundary_points", h}};
    }
    json p = part(cond, bad == 0, w);
    p["violations"] = bad;
    return p;
  }

  // ---------------------------------------------------------------- Assumption 3.2.1
  json assumption_321(bool ok221) {
    json parts = json::array({inherited(ok221)});
    // (a) pi/4 <= theta*. (theta* <= pi/3 is a convention, not a condition on the input: any
    // lower bound may be asserted, and a larger one "does not give any better results".)
    {
      const bool ok = !min_pair_ || angle_at_least(*min_pair_, 2);
      parts.push_back(part("(a) theta* >= pi/4", ok, min_pair_ ? min_witness_ : json(nullptr)));
    }
    // (b) no vertex has degree above min{7, floor(2 pi / theta*)} (see assumptions.h for why
    // only 7 is tested).
    {
      long bound = 7;
      if (min_pair_) {
        const long double th = std::min<long double>(min_witness_["degrees"].get<double>(), 60.0L) *
                               std::numbers::pi_v<long double> / 180.0L;
        if (th > 0) {
          const long double q = std::floor(2.0L * std::numbers::pi_v<long double> / th);
          bound = std::min<long>(7, std::max<long>(static_cast<long>(q), static_cast<long>(max_degree_)));
        }
      } else {
        bound = 6;  // no angle: theta* = pi/3 may be asserted, floor(2 pi / theta*) = 6
      }
      const bool ok = max_degree_ <= 7;
      json w = nullptr;
      for (Index x = 0; x < vertex_.size(); ++x)
        if (vertex_[x].spokes.size() == max_degree_ && max_degree_ > 0) {
          w = {{"vertex", vid(x)}, {"degree", max_degree_}, {"bound", bound}};
          break;
        }
      parts.push_back(part("(b) no vertex has degree above d = min{7, floor(2 pi/theta*)}", ok, w));
    }
    // (c) at every vertex whose k consecutive angles are all acute, prod 2 cos(theta_i) <= 2.
    {
      json w = nullptr;
      long bad = 0, checked = 0;
      long double worst = -1;
      for (Index x = 0; x < vertex_.size(); ++x) {
        const auto& sp = vertex_[x].spokes;
        const std::size_t k = sp.size();
        if (k < 2) continue;
        // The counter-clockwise angle from S_i to S_{i+1} is below pi/2 for every i: exact signs
        // first (most vertices fail at once, a vertex of degree 2 always), the values only then.
        bool acute = true;
        for (std::size_t i = 0; i < k && acute; ++i) {
          acute = cross_sign(g_, x, sp[i], sp[(i + 1) % k]) > 0 && dot_sign(g_, x, sp[i], sp[(i + 1) % k]) > 0;
        }
        if (!acute) continue;
        Rational num = 1, den = 1;  // prod (2 dot_i)^2 and (prod |u_j|^2)^2
        for (std::size_t i = 0; i < k; ++i) {
          const Pair p = pair_of(g_, x, sp[i], sp[(i + 1) % k]);
          num *= 4 * p.dot * p.dot;
          den *= p.lu;
        }
        ++checked;
        den *= den;
        const bool ok = num <= 4 * den;
        const long double product = std::sqrt(ld(num / den));
        if (!ok) ++bad;
        // The witness: the first failing vertex if any fails, else the largest product.
        if ((!ok && bad == 1) || (bad == 0 && product > worst)) {
          worst = product;
          w = {{"vertex", vid(x)}, {"degree", k}, {"product", static_cast<double>(product)},
               {"product_squared_exact", exact::str(num / den)}};
        }
      }
      json p = part("(c) prod 2 cos(theta_i) <= 2 at every vertex whose angles theta_i are all acute", bad == 0, w);
      p["vertices_checked"] = checked;
      p["violations"] = bad;
      parts.push_back(p);
    }
    return assumption("Assumption 3.2.1", kLine321, parts);
  }

  // ---------------------------------------------------------------- Assumption 3.3.3
  json assumption_333(bool ok221) {
    json w = nullptr;
    long bad = 0, pairs = 0;
    for (Index x = 0; x < vertex_.size(); ++x) {
      for_consecutive(x, [&](const Spoke& s, const Spoke& t) {
        ++pairs;
        // Definition 3.3.2 (a), theta >= pi/3: surely so when the double angle (within
        // kAngleError of the exact one) exceeds pi/3 by twice that; otherwise exactly.
        const double a = approx_angle(x, s, t);
        if (a == a && a > std::numbers::pi / 3 + 2 * kAngleError) return;
        const Pair p = pair_of(g_, x, s, t);
        if (angle_at_least(p, 4)) return;
        const Essential e = essential(p.lu / p.lv);
        const bool ess1 = e.xi2 == 1;
        bool ok;
        std::string which;
        if (angle_at_least(p, 2)) {  // (b) pi/4 <= theta < pi/3
          which = "(b)";
          const Rational c2 = p.dot * p.dot / p.prod();  // cos^2 theta, theta acute here
          ok = ess1 || (4 * c2 <= e.xi2 && e.xi2 * c2 <= 1);
        } else {
          which = "(c)";
          ok = ess1;
        }
        if (ok) return;
        if (bad++ == 0) {
          w = {{"vertex", vid(x)}, {"segments", {sid(s.segment), sid(t.segment)}},
               {"degrees", degrees(p.dot, p.cross)}, {"case", which},
               {"ess", static_cast<double>(std::sqrt(ld(e.xi2)))}, {"ess_squared_exact", exact::str(e.xi2)}};
          // How far ess is from 1 (from below 2, the same power of two): readings of the exact
          // xi^2 - 1 and 4 - xi^2, since ess itself may round to 1 or 2.
          const long double xi = std::sqrt(ld(e.xi2));
          w["ess_minus_1"] = static_cast<double>(ld(e.xi2 - 1) / (xi + 1));
          w["two_minus_ess"] = static_cast<double>(ld(4 - e.xi2) / (xi + 2));
          if (which == "(b)") {
            const long double c = std::sqrt(ld(p.dot * p.dot / p.prod()));
            w["allowed"] = {static_cast<double>(2 * c), static_cast<double>(1 / c)};
          }
        }
      });
    }
    json p = part("(a) consecutive adjoining segments have pairwise acceptable lengths (Definition 3.3.2)",
                  bad == 0, w);
    p["pairs"] = pairs;
    p["violations"] = bad;
    return assumption("Assumption 3.3.3", kLine333, json::array({inherited(ok221), p}));
  }

  // ---------------------------------------------------------------- Assumption 5.4.1
  json assumption_541(bool ok221) {
    json w = nullptr;
    long bad = 0, pairs = 0, exempt = 0;
    long double worst = -1;
    json worst_item = nullptr;
    for (Index x = 0; x < vertex_.size(); ++x) {
      const auto& sp = vertex_[x].spokes;
      for (std::size_t i = 0; i < sp.size(); ++i)
        for (std::size_t j = i + 1; j < sp.size(); ++j) {
          // They meet at angle pi: exact signs.
          if (cross_sign(g_, x, sp[i], sp[j]) == 0 && dot_sign(g_, x, sp[i], sp[j]) < 0) { ++exempt; continue; }
          ++pairs;
          // |S1|/|S2| = 2^j exactly: surely not when the double ratio is not within its error
          // of a power of 4; otherwise (and where the double is not guaranteed) exactly. The
          // exact values are also what a reported pair shows, and the largest deviation is
          // compared exactly among the pairs whose double reading could reach it.
          const double r = approx_ratio(g_, x, sp[i], sp[j]);
          const bool surely_not_power = r == r && !may_be_power_of_4(r);
          if (surely_not_power && bad > 0 && approx_deviation(r) + kDevMargin < worst) { ++bad; continue; }
          const Pair p = pair_of(g_, x, sp[i], sp[j]);
          const Essential e = essential(p.lu / p.lv);
          if (e.xi2 == 1) continue;  // |S1|/|S2| = 2^j exactly
          ++bad;
          // log2(|S1|/|S2|) = j + log2(xi); the deviation is the distance to the nearest integer.
          const long double l = static_cast<long double>(e.j) + 0.5L * std::log2(ld(e.xi2));
          const long double dev = std::fabs(l - std::round(l));
          const json item = {{"vertex", vid(x)}, {"segments", {sid(sp[i].segment), sid(sp[j].segment)}},
                             {"length_ratio", static_cast<double>(std::sqrt(ld(p.lu / p.lv)))},
                             {"squared_ratio_exact", exact::str(p.lu / p.lv)},
                             {"log2_ratio", static_cast<double>(l)}, {"deviation", static_cast<double>(dev)}};
          if (bad == 1) w = item;  // the first violation
          if (dev > worst) { worst = dev; worst_item = item; }  // the largest deviation (a reading)
        }
    }
    json p = part("(a) adjoining segments meeting at an angle other than pi have |S1|/|S2| = 2^k", bad == 0, w);
    p["pairs"] = pairs;
    p["exempt_straight_pairs"] = exempt;
    p["violations"] = bad;
    p["max_deviation"] = worst_item;
    return assumption("Assumption 5.4.1", kLine541, json::array({inherited(ok221), p}));
  }

  // Theorems whose hypotheses on the INPUT are the assumptions above (their hypotheses on the
  // algorithm's parameters, kappa or kappa-hat, are not about the input and are not checked).
  static json theorems(bool a221, bool a321, bool a333, bool a541) {
    struct T { const char* name; int line; const char* needs; bool holds; };
    const T list[] = {
        {"Theorem 3.2.7", 661, "Assumption 3.2.1", a321},
        {"Theorem 3.3.8", 793, "Assumption 3.3.3", a333},
        {"Theorem 5.4.4", 1334, "Assumption 5.4.1", a541},
        {"Corollary 5.6.1", 1535, "Assumption 5.4.1", a541},
        {"Corollary 5.7.3", 1678, "Assumption 2.2.1", a221},
        {"Corollary 6.1.6", 1920, "Assumption 2.2.1", a221},
        {"Theorem 6.2.3", 1982, "Assumption 5.4.1", a541},
        {"Corollary 6.2.4", 2032, "Assumption 5.4.1", a541},
    };
    json out = json::array();
    for (const T& t : list)
      out.push_back({{"name", t.name}, {"line", t.line}, {"requires", t.needs}, {"input_hypotheses_hold", t.holds}});
    return out;
  }
};

}  // namespace

json classify_assumptions(const Pslg& g) { return Classifier(g).run(); }

}  // namespace drlab::verify
