#include "verify/theorems_ch7.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "verify/constants.h"
#include "verify/mesh_topology.h"
#include "verify/outward.h"
#include "verify/rounded.h"

namespace drlab::verify {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Rounding policy. Every length, dot and cross product is an exact rational; what is not is
// the comparison with a transcendental bound (logs, powers of 2 cos alpha, h_alpha). Those are
// evaluated in double (errors ~1e-15 relative) and the decision is taken only beyond a slack:
//  * kLogSlack (Lemma 7.0.5): |margin| <= 1e-9 on the log scale (a factor 1 + 1e-9 in the
//    length ratio) is "within rounding", counted apart, never a failure -- the spiral mesh
//    meets the lemma with equality, so its rounded coordinates land on both sides;
//  * kAlphaSlack, kBoundSlack (Theorems 7.2.2, 7.3.2): the minimum angle, known to ~1e-16
//    relative, is widened to alpha (1 -+ 1e-12), the bound taken at both ends and widened by
//    1e-9 relative. The integral's enclosure is rigorous; a claim is decided when the
//    enclosure clears the widened bound, and "undecided" (a failure: a check never passes what
//    it could not decide) if the cell budget runs out first.
constexpr double kLogSlack = 1e-9;
constexpr double kAlphaSlack = 1e-12;
constexpr double kBoundSlack = 1e-9;

// One ulp down / up: verify/outward.h's inline bit-pattern step (the same doubles as
// std::nextafter toward -inf / +inf, without the libm call).
using outward::down;
using outward::up;

// A double <= r (resp. >= r), exactly.
double rational_down(const Rational& r) {
  double d = exact::approx(r);
  if (Rational(d) > r) d = down(d);
  return d;
}
double rational_up(const Rational& r) {
  double d = exact::approx(r);
  if (Rational(d) < r) d = up(d);
  return d;
}

Json vertex_json(const TriMesh& m, Index v) {
  return Json{{"vertex", static_cast<long long>(v) + m.first_index}, {"at", {m.points[v].x, m.points[v].y}}};
}

// atan2(|approx(cross)|, approx(dot)) of the exact cross and dot products at r, bit for bit:
// verify/rounded.h computes the exact values correctly rounded without GMP.
double corner_angle(const Point2& r, const Point2& p, const Point2& q) { return rounded::corner_angle(r, p, q); }

// The first hypothesis every Chapter VII statement shares: T is a triangulation (the basic
// complex check: a simplicial complex of counter-clockwise triangles covering the domain).
std::string triangulation_not_met(const TheoremInput& in) {
  const CheckResult* c = in.basic.find("complex");
  if (c == nullptr || !c->passed) return "T is a triangulation (the complex check failed)";
  if (in.mesh.triangles.empty()) return "T is a triangulation (no triangles)";
  return "";
}

// Chapter VII's standing assumption: T is maximal, no edge can be added without crossing one.
// For a triangulated region that is a single boundary loop turning left (or straight) at every
// boundary vertex: a convex polygon, no holes. Returns "" when it holds.
std::string maximality_not_met(const TriMesh& mesh, const MeshTopology& topo) {
  std::vector<Index> out(mesh.points.size(), kNoIndex), in(mesh.points.size(), kNoIndex);
  std::size_t boundary = 0;
  for (const auto& e : topo.edges()) {
    if (e.kind != MeshTopology::EdgeKind::Boundary) continue;
    const Index h = e.h_uv != kNoIndex ? e.h_uv : e.h_vu;
    const Index a = topo.origin(h), b = topo.dest(h);
    if (out[a] != kNoIndex || in[b] != kNoIndex) return "maximal (a boundary vertex where the boundary touches itself)";
    out[a] = b;
    in[b] = a;
    ++boundary;
  }
  if (boundary == 0) return "maximal (no boundary)";
  Index start = kNoIndex;
  for (Index v = 0; v < out.size(); ++v) {
    if (out[v] != kNoIndex) {
      start = v;
      break;
    }
  }
  std::size_t walked = 0;
  Index v = start;
  do {
    const Index next = out[v];
    if (next == kNoIndex || in[v] == kNoIndex) return "maximal (an open boundary)";
    if (exact::orient(mesh.points[in[v]], mesh.points[v], mesh.points[next]) < 0) {
      return "maximal (the boundary turns right at vertex " + std::to_string(v + mesh.first_index) +
             ": a non-convex domain)";
    }
    v = next;
    ++walked;
  } while (v != start && walked <= boundary);
  if (walked != boundary) return "maximal (more than one boundary loop: holes or several pieces)";
  return "";
}

// min{(18), (19)} of Theorem 7.2.2 at alpha; (18) only where h_alpha > 0.
double whirl_bound(double alpha) {
  const double b19 = constants::whirl_bound_19(alpha);
  const double b18 = constants::h_alpha(alpha) > 0 ? constants::whirl_bound_18(alpha) : kInf;
  return std::isfinite(b18) ? std::min(b18, b19) : b19;
}

struct BoundInterval {
  double lo, hi;
};
BoundInterval widen(double (*f)(double), double alpha) {
  const double a = f(alpha * (1 - kAlphaSlack)), b = f(alpha * (1 + kAlphaSlack));
  return {std::min(a, b) * (1 - kBoundSlack), std::max(a, b) * (1 + kBoundSlack)};
}

// The spokes of v in counter-clockwise order, one list per fan; closed fans flagged.
struct Fan {
  std::vector<Index> spokes;  // far endpoints
  bool closed = false;
};
std::vector<Fan> fans_of(const MeshTopology& topo, Index v) {
  std::vector<Fan> fans;
  std::vector<Index> seen;
  for (const Index* h0 = topo.out_begin(v); h0 != topo.out_end(v); ++h0) {
    if (std::find(seen.begin(), seen.end(), *h0) != seen.end()) continue;
    // Back up clockwise to the fan's first spoke (or around to h0).
    Index h = *h0;
    bool closed = false;
    for (std::size_t guard = 0;; ++guard) {
      const Index c = topo.cw(h);
      if (c == kNoIndex) break;
      if (c == *h0 || guard > 1u << 20) {
        closed = true;
        h = *h0;
        break;
      }
      h = c;
    }
    Fan f;
    f.closed = closed;
    const Index first = h;
    for (std::size_t guard = 0; guard <= 1u << 20; ++guard) {
      seen.push_back(h);
      f.spokes.push_back(topo.dest(h));
      const Index n = topo.ccw(h);
      if (n == kNoIndex) {
        f.spokes.push_back(topo.origin(MeshTopology::prev(h)));
        break;
      }
      if (n == first) break;
      h = n;
    }
    fans.push_back(std::move(f));
  }
  return fans;
}

}  // namespace

double minimum_angle(const TriMesh& mesh) {
  double lo = kInf;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      lo = std::min(lo, corner_angle(mesh.points[t.v[k]], mesh.points[t.v[(k + 1) % 3]], mesh.points[t.v[(k + 2) % 3]]));
    }
  }
  return lo;
}

// ---- the integral of 1/lfs_T along an edge ------------------------------------------------

EdgeIntegral integrate_inverse_lfs_t(const LfsT& lfs, Index p, Index q, const Rational& t0, const Rational& t1,
                                     const std::function<bool(double, double)>& stop, std::size_t max_cells) {
  struct Knot {
    Rational t;
    double mu_lo, mu_hi;
  };
  struct Cell {
    std::size_t a, b;  // knots
    double lo, hi;
  };
  EdgeIntegral out;
  Rational L2;
  exact::squared_distance(lfs.mesh().points[p], lfs.mesh().points[q], L2);
  double L_lo, L_hi;
  sqrt_bounds(L2, L_lo, L_hi);
  std::vector<Knot> knots;
  const auto knot = [&](const Rational& t, double hint) {
    const LfsTValue v = lfs.query(lfs.on_segment(p, q, t), hint);
    ++out.queries;
    Knot k{t, 0, kInf};
    if (v.has_lfs) sqrt_bounds(Rational(v.lfs2 / L2), k.mu_lo, k.mu_hi);
    knots.push_back(k);
    return knots.size() - 1;
  };
  const auto bound_cell = [&](Cell& c) {
    const Knot& A = knots[c.a];
    const Knot& B = knots[c.b];
    const Rational h = B.t - A.t;
    // mu >= (A- + B- - h)/2 and mu <= (A+ + B+ + h)/2 on the cell (1-Lipschitz), exactly.
    const Rational m = (Rational(A.mu_lo) + Rational(B.mu_lo) - h) / 2;
    const Rational M = (Rational(A.mu_hi) + Rational(B.mu_hi) + h) / 2;
    const double h_lo = rational_down(h), h_hi = rational_up(h);
    c.lo = std::isfinite(A.mu_hi + B.mu_hi) ? std::max(0.0, down(h_lo / rational_up(M))) : 0.0;
    c.hi = m.sign() > 0 ? up(h_hi / rational_down(m)) : kInf;
    if (c.hi == 0) c.hi = kInf;  // m rounded to 0
  };
  constexpr int kInitial = 4;
  std::vector<Cell> cells;
  std::size_t prev = knot(t0, 0);
  for (int i = 1; i <= kInitial; ++i) {
    const Rational t = t0 + (t1 - t0) * Rational(i, kInitial);
    const double hint = std::isfinite(knots[prev].mu_hi) ? knots[prev].mu_hi * L_hi * 2 : 0;
    const std::size_t k = knot(t, hint);
    Cell c{prev, k, 0, 0};
    bound_cell(c);
    cells.push_back(c);
    prev = k;
  }
  for (;;) {
    double lo = 0, hi = 0;
    for (const Cell& c : cells) {
      lo = down(lo + c.lo);
      hi = up(hi + c.hi);
    }
    out.lo = std::max(0.0, lo);
    out.hi = hi;
    out.cells = cells.size();
    if (stop(out.lo, out.hi) || cells.size() >= max_cells) return out;
    // Bisect the cells that dominate the enclosure's width: every cell with no lower bound on
    // mu yet if there is one (near a vertex whose lfs_T is tiny: one cell per halving), else
    // every cell at least as wide as the mean. Deterministic (index order).
    std::vector<std::size_t> order;
    bool unresolved = false;
    double width = 0;
    for (const Cell& c : cells) {
      unresolved = unresolved || !std::isfinite(c.hi);
      width += c.hi - c.lo;
    }
    const double mean = width / static_cast<double>(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const bool split = unresolved ? !std::isfinite(cells[i].hi) : cells[i].hi - cells[i].lo >= mean;
      if (split) order.push_back(i);
    }
    if (order.empty()) {  // equal widths whose rounded mean exceeds them all: split the widest
      std::size_t w = 0;
      for (std::size_t i = 1; i < cells.size(); ++i) {
        if (cells[i].hi - cells[i].lo > cells[w].hi - cells[w].lo) w = i;
      }
      order.push_back(w);
    }
    const std::size_t batch = std::min(order.size(), max_cells - cells.size());
    for (std::size_t j = 0; j < batch; ++j) {
      Cell& c = cells[order[j]];
      const Rational mid = (knots[c.a].t + knots[c.b].t) / 2;
      const double hint = std::isfinite(knots[c.a].mu_hi) ? knots[c.a].mu_hi * L_hi * 1.5 : 0;
      const std::size_t k = knot(mid, hint);
      Cell right{k, c.b, 0, 0};
      c.b = k;
      bound_cell(c);
      bound_cell(right);
      cells.push_back(right);
    }
  }
}

// ---- Lemma 7.0.5 ---------------------------------------------------------------------------

// Mitchell's proof walks from e to f through the triangles at the common endpoint: across a
// triangle with angle beta at the vertex the edge length changes by at most
// sin(beta + alpha)/sin(alpha) <= (2 cos alpha)^(beta/alpha), and the betas add up to the
// angle swept. So angle ef is the angle swept through the fan (for a closed fan the shorter
// way round: the geometric angle; for a boundary vertex of a maximal T, also the geometric
// angle). In logs: |ln(|e|/|f|)| <= h_alpha angle ef, h_alpha = ln(2 cos alpha)/alpha.
MitchellMeasure lemma_7_0_5_measure(const TriMesh& mesh, double alpha) {
  MitchellMeasure m;
  const MeshTopology topo(mesh);
  const double h = constants::h_alpha(alpha);
  for (Index v = 0; v < mesh.points.size(); ++v) {
    if (!topo.vertex_used(v)) continue;
    for (const Fan& fan : fans_of(topo, v)) {
      const std::size_t k = fan.spokes.size();
      std::vector<double> log_len(k), sweep(k, 0.0);
      for (std::size_t i = 0; i < k; ++i) {
        log_len[i] = 0.5 * std::log(rounded::squared_distance(mesh.points[v], mesh.points[fan.spokes[i]]));
        if (i > 0) sweep[i] = sweep[i - 1] + corner_angle(mesh.points[v], mesh.points[fan.spokes[i - 1]], mesh.points[fan.spokes[i]]);
      }
      const std::size_t distinct = k;  // each spoke once (a closed fan does not repeat its first)
      for (std::size_t i = 0; i < distinct; ++i) {
        for (std::size_t j = i + 1; j < distinct; ++j) {
          double angle = sweep[j] - sweep[i];
          if (fan.closed) angle = corner_angle(mesh.points[v], mesh.points[fan.spokes[i]], mesh.points[fan.spokes[j]]);
          const double lr = std::fabs(log_len[i] - log_len[j]);
          const double margin = h * angle - lr;
          ++m.pairs;
          if (margin < -kLogSlack) {
            if (m.fails++ == 0) {
              m.fail_vertex = v;
              m.fail_e = fan.spokes[i];
              m.fail_f = fan.spokes[j];
            }
          } else if (margin <= kLogSlack) {
            ++m.within_rounding;
          }
          const double bound = h * angle;
          const double ratio = bound > 0 ? lr / bound : (lr > 0 ? kInf : 0);
          if (ratio > m.worst_ratio) {
            m.worst_ratio = ratio;
            m.vertex = v;
            const bool i_longer = log_len[i] >= log_len[j];
            m.e_end = i_longer ? fan.spokes[i] : fan.spokes[j];
            m.f_end = i_longer ? fan.spokes[j] : fan.spokes[i];
            m.angle = angle;
            m.length_ratio = std::exp(lr);
          }
        }
      }
    }
  }
  return m;
}

CheckResult lemma_7_0_5(const TheoremInput& in) {
  CheckResult r;
  r.name = "lemma-7.0.5";
  r.what = "edges e, f at a common endpoint have |e|/|f| <= (2 cos alpha)^(angle ef / alpha), alpha the minimum "
           "angle (Lemma 7.0.5, Mitchell)";
  Json details{{"theorem", "Lemma 7.0.5"}, {"bound", "|ln(|e|/|f|)| <= h_alpha angle(ef), h_alpha = ln(2 cos alpha)/alpha"}};
  std::string not_met = triangulation_not_met(in);
  // A degenerate triangle (minimum angle 0, e.g. a run stopped at the precision floor) makes
  // (2 cos α)^(∠/α) infinite: the lemma says nothing.
  const double alpha = not_met.empty() ? minimum_angle(in.mesh) : 0.0;
  if (not_met.empty() && !(alpha > 0)) not_met = "a minimum angle alpha > 0 (the mesh has a degenerate triangle)";
  details["applicable"] = not_met.empty();
  if (!not_met.empty()) {
    details["hypothesis_not_met"] = not_met;
    r.details = details;
    r.passed = true;
    r.summary = "not applicable: " + not_met;
    return r;
  }
  const MitchellMeasure m = lemma_7_0_5_measure(in.mesh, alpha);
  details["alpha_deg"] = constants::deg(alpha);
  details["h_alpha"] = constants::h_alpha(alpha);
  details["items"] = m.pairs;
  details["failures"] = m.fails;
  details["within_rounding"] = m.within_rounding;
  details["log_slack"] = kLogSlack;
  if (m.vertex != kNoIndex) {
    r.worst = Json{{"log_ratio_over_bound", m.worst_ratio},
                   {"length_ratio", m.length_ratio},
                   {"bound", std::exp(constants::h_alpha(alpha) * m.angle)},
                   {"angle_deg", constants::deg(m.angle)}};
    r.witness = Json{{"vertex", vertex_json(in.mesh, m.vertex)},
                     {"e_to", vertex_json(in.mesh, m.e_end)},
                     {"f_to", vertex_json(in.mesh, m.f_end)}};
  }
  if (m.fails > 0) {
    details["first_failure"] = Json{{"vertex", vertex_json(in.mesh, m.fail_vertex)},
                                    {"e_to", vertex_json(in.mesh, m.fail_e)},
                                    {"f_to", vertex_json(in.mesh, m.fail_f)}};
  }
  r.details = details;
  r.passed = m.fails == 0;
  char buf[220];
  std::snprintf(buf, sizeof buf,
                "%s; worst ln(|e|/|f|) / (h_alpha angle) = %.6g (bound 1) over %zu edge pairs, alpha = %.6g deg "
                "(%zu within rounding)",
                m.fails == 0 ? "holds" : "FAILS", m.worst_ratio, m.pairs, constants::deg(alpha), m.within_rounding);
  r.summary = buf;
  return r;
}

// ---- Theorem 7.2.2 -------------------------------------------------------------------------

// Per half-edge (p, m) of every edge pq (both directions): int_p^m 1/lfs_T <= min{(18), (19)}
// at T's minimum angle alpha. Hypotheses: T a triangulation, maximal (Chapter VII's standing
// assumption, used by Lemma 7.2.1: every triangle at p is one of p's fan, and nothing lies
// outside the triangulated region).
constexpr std::size_t kMaxCells722 = 1 << 12;

CheckResult theorem_7_2_2(const TheoremInput& in) {
  CheckResult r;
  r.name = "theorem-7.2.2";
  r.what = "every half-edge (p, m), m the midpoint of edge pq, has int_p^m 1/lfs_T <= min{(18), (19)} at the "
           "minimum angle alpha (Theorem 7.2.2)";
  Json details{{"theorem", "Theorem 7.2.2"}, {"bound", "min{(18), (19)} (verify/constants.h whirl_bound_18/19)"}};
  std::string not_met = triangulation_not_met(in);
  std::unique_ptr<MeshTopology> topo;
  if (not_met.empty()) {
    topo = std::make_unique<MeshTopology>(in.mesh);
    not_met = maximality_not_met(in.mesh, *topo);
  }
  if (not_met.empty() && !(minimum_angle(in.mesh) > 0)) {
    not_met = "a minimum angle alpha > 0 (the mesh has a degenerate triangle)";
  }
  details["applicable"] = not_met.empty();
  if (!not_met.empty()) {
    // The measurement is the expensive part and says nothing here: not run.
    details["hypothesis_not_met"] = not_met;
    r.details = details;
    r.passed = true;
    r.summary = "not applicable: " + not_met;
    return r;
  }
  const double alpha = minimum_angle(in.mesh);
  const BoundInterval B = widen(&whirl_bound, alpha);
  details["alpha_deg"] = constants::deg(alpha);
  details["bound_value"] = whirl_bound(alpha);
  details["bound_18"] = constants::h_alpha(alpha) > 0 ? Json(constants::whirl_bound_18(alpha)) : Json(nullptr);
  details["bound_19"] = constants::whirl_bound_19(alpha);
  const LfsT lfs(in.mesh);
  std::size_t items = 0, fails = 0, undecided = 0, queries = 0;
  struct Worst {
    Index p = kNoIndex, q = kNoIndex;
    EdgeIntegral I;
  } worst;
  std::vector<Worst> halves;
  Json failed = Json::array();
  const Rational zero(0), half(1, 2);
  const auto decide = [&](double lo, double hi) { return hi <= B.lo || lo > B.hi; };
  // Bounded like every run: after Options::integral_seconds the remaining half-edges are left
  // unchecked and counted (`unchecked`; the summary says so): they are neither passes nor failures.
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(in.options.integral_seconds));
  std::size_t unchecked = 0;
  for (const auto& [u, v] : lfs.edges()) {
    for (int dir = 0; dir < 2; ++dir) {
      const Index p = dir == 0 ? u : v, q = dir == 0 ? v : u;
      if (unchecked > 0 || ((items & 63) == 0 && std::chrono::steady_clock::now() >= deadline)) {
        ++unchecked;
        continue;
      }
      const EdgeIntegral I = integrate_inverse_lfs_t(lfs, p, q, zero, half, decide, kMaxCells722);
      ++items;
      queries += I.queries;
      const bool fail = I.lo > B.hi, holds = I.hi <= B.lo;
      if (fail || !holds) {
        fail ? ++fails : ++undecided;
        if (failed.size() < 10) {
          failed.push_back(Json{{"p", vertex_json(in.mesh, p)}, {"q", vertex_json(in.mesh, q)},
                                {"integral_lo", I.lo}, {"integral_hi", I.hi}, {"decided", fail}});
        }
      }
      halves.push_back({p, q, I});
    }
  }
  // The largest integral, for the report: refine the half-edge with the largest upper end to
  // 1e-3 relative until it stays the largest (at most 8 rounds). Then max I lies in
  // [lo of the chosen half-edge, max over half-edges of hi], both rigorous. Never changes a decision.
  std::vector<char> refined(halves.size(), 0);
  const auto by_hi = [](const Worst& a, const Worst& b) { return a.I.hi < b.I.hi; };
  for (int round = 0; round < 8 && !halves.empty(); ++round) {
    const std::size_t i = static_cast<std::size_t>(std::max_element(halves.begin(), halves.end(), by_hi) - halves.begin());
    if (refined[i]) break;
    const EdgeIntegral I = integrate_inverse_lfs_t(
        lfs, halves[i].p, halves[i].q, zero, half, [](double lo, double hi) { return hi - lo <= 1e-3 * lo; }, 1 << 14);
    halves[i].I.lo = std::max(halves[i].I.lo, I.lo);
    halves[i].I.hi = std::min(halves[i].I.hi, I.hi);
    refined[i] = 1;
  }
  if (!halves.empty()) {
    const double max_hi = std::max_element(halves.begin(), halves.end(), by_hi)->I.hi;
    std::size_t best = 0;
    for (std::size_t i = 0; i < halves.size(); ++i) {
      if (halves[i].I.lo > halves[best].I.lo) best = i;
    }
    worst = halves[best];
    worst.I.hi = max_hi;  // [largest lower end, largest upper end] encloses max I
    r.worst = Json{{"integral_lo", worst.I.lo}, {"integral_hi", worst.I.hi}, {"bound", whirl_bound(alpha)},
                   {"integral_over_bound", worst.I.hi / whirl_bound(alpha)}};
    r.witness = Json{{"p", vertex_json(in.mesh, worst.p)}, {"q", vertex_json(in.mesh, worst.q)}};
  }
  details["items"] = items;
  details["failures"] = fails;
  details["undecided"] = undecided;
  details["unchecked_time_budget"] = unchecked;
  details["lfs_queries"] = queries;
  details["alpha_slack_relative"] = kAlphaSlack;
  details["bound_slack_relative"] = kBoundSlack;
  if (!failed.empty()) details["failed"] = failed;
  r.details = details;
  r.passed = fails == 0 && undecided == 0;
  char buf[240];
  std::snprintf(buf, sizeof buf,
                "%s; worst int_p^m 1/lfs_T in [%.6g, %.6g] (bound %.6g at alpha = %.6g deg) over %zu half-edges%s",
                fails > 0 ? "FAILS" : (undecided > 0 ? "UNDECIDED" : "holds"), worst.I.lo, worst.I.hi,
                whirl_bound(alpha), constants::deg(alpha), items,
                (std::string(undecided > 0 ? ", " + std::to_string(undecided) + " undecided" : "") +
                 (unchecked > 0 ? ", " + std::to_string(unchecked) + " left unchecked at the time budget" : ""))
                    .c_str());
  r.summary = buf;
  return r;
}

// ---- Theorem 7.3.2 -------------------------------------------------------------------------

namespace {

// Recognises the spiral mesh on n (Definition 7.3.1): n triangles, n + 2 vertices, one vertex
// p in every triangle whose fan is open with spokes q_0..q_n (counter-clockwise), and each q_i
// at p + |p q_0| (2 cos alpha)^-i (cos(phi_0 + alpha i), sin(phi_0 + alpha i)), alpha = pi/n,
// within 1e-9 of its radius (the generator's doubles are the spiral's points rounded, radii by
// repeated division; the tolerance classifies the input, it decides no claim).
struct Spiral {
  std::size_t n = 0;
  Index p = kNoIndex;
  std::vector<Index> q;
  std::string not_met;
};
Spiral recognise_spiral(const TriMesh& mesh) {
  Spiral s;
  const std::size_t n = mesh.triangles.size();
  if (n < 4 || n % 2 != 0) {
    s.not_met = "the spiral mesh on an even n >= 4 (the triangle count is not such an n)";
    return s;
  }
  std::vector<std::size_t> count(mesh.points.size(), 0);
  for (const auto& t : mesh.triangles)
    for (Index v : t.v) ++count[v];
  Index p = kNoIndex;
  for (Index v = 0; v < count.size(); ++v) {
    if (count[v] == n) p = v;
  }
  std::size_t used = 0;
  for (std::size_t c : count) used += c > 0;
  if (p == kNoIndex || used != n + 2) {
    s.not_met = "the spiral mesh (no vertex in every triangle, or not n + 2 vertices)";
    return s;
  }
  const MeshTopology topo(mesh);
  const std::vector<Fan> fans = fans_of(topo, p);
  if (fans.size() != 1 || fans[0].closed || fans[0].spokes.size() != n + 1) {
    s.not_met = "the spiral mesh (p's fan is not one open fan of n + 1 spokes)";
    return s;
  }
  const double alpha = constants::kPi / static_cast<double>(n);
  const Point2 P = mesh.points[p];
  const Point2 Q0 = mesh.points[fans[0].spokes[0]];
  const double r0 = std::hypot(Q0.x - P.x, Q0.y - P.y), phi0 = std::atan2(Q0.y - P.y, Q0.x - P.x);
  const double c = 2 * std::cos(alpha);
  for (std::size_t i = 0; i <= n; ++i) {
    const double ri = r0 * std::pow(c, -static_cast<double>(i));
    const Point2 Qi = mesh.points[fans[0].spokes[i]];
    const double ex = P.x + ri * std::cos(phi0 + alpha * static_cast<double>(i));
    const double ey = P.y + ri * std::sin(phi0 + alpha * static_cast<double>(i));
    if (std::hypot(Qi.x - ex, Qi.y - ey) > 1e-9 * ri) {
      s.not_met = "the spiral mesh on n = " + std::to_string(n) + " (q_" + std::to_string(i) +
                  " is not at (alpha i, g_alpha(alpha i)))";
      return s;
    }
  }
  s.n = n;
  s.p = p;
  s.q = fans[0].spokes;
  return s;
}

}  // namespace

SpiralBounds spiral_lower_bounds(std::size_t n_int) {
  SpiralBounds b{};
  const double n = static_cast<double>(n_int);
  b.alpha = constants::kPi / n;  // Definition 7.3.1's alpha
  b.h_alpha = constants::h_alpha(b.alpha);
  b.eps_n = std::max(10 * constants::kPi / (n * std::log(2.0)), -2 * std::log2(std::cos(b.alpha)));
  b.scale = std::log(2.0) / b.alpha * std::log(1 / b.alpha);
  b.theorem = (1 - b.eps_n) * b.scale;
  b.proof_23 = (b.h_alpha - 5) * std::log(1 / b.alpha);
  return b;
}

constexpr std::size_t kMaxCells732 = 1 << 15;

CheckResult theorem_7_3_2(const TheoremInput& in) {
  CheckResult r;
  r.name = "theorem-7.3.2";
  r.what = "on the spiral mesh on n, every spoke (p, q_i), i <= n/2, has int 1/lfs_T >= (1 - eps_n) ln 2 (1/alpha) "
           "ln(1/alpha), alpha = pi/n, and >= (h_alpha - 5) ln(1/alpha) (the proof's (23), n >= 10) (Theorem 7.3.2)";
  Json details{{"theorem", "Theorem 7.3.2"},
               {"bound", "max{(1 - eps_n) ln 2 (1/alpha) ln(1/alpha), (h_alpha - 5) ln(1/alpha)}; eps_n = "
                         "max{10 pi/(n ln 2), -2 log2 cos(pi/n)}, the smallest eps with N(eps) <= n"}};
  std::string not_met = triangulation_not_met(in);
  Spiral s;
  if (not_met.empty()) {
    s = recognise_spiral(in.mesh);
    not_met = s.not_met;
  }
  if (not_met.empty() && s.n < 10) not_met = "n >= 10 (the proof's N >= 10, so that h_alpha >= 2)";
  details["applicable"] = not_met.empty();
  if (!not_met.empty()) {
    details["hypothesis_not_met"] = not_met;
    r.details = details;
    r.passed = true;
    r.summary = "not applicable: " + not_met;
    return r;
  }
  const SpiralBounds sb = spiral_lower_bounds(s.n);
  const double alpha = sb.alpha, h = sb.h_alpha, eps_n = sb.eps_n, scale = sb.scale;
  const double b_thm = sb.theorem, b_23 = sb.proof_23;
  // Both bounds are evaluated in double at alpha = pi/n; widened by kBoundSlack (relative).
  const auto widen_one = [](double b) { return BoundInterval{b - std::fabs(b) * kBoundSlack, b + std::fabs(b) * kBoundSlack}; };
  const BoundInterval Bt = widen_one(b_thm), B23 = widen_one(b_23);
  const double need_hi = std::max(Bt.hi, B23.hi), need_lo = std::max(Bt.lo, B23.lo);
  details["n"] = s.n;
  details["alpha_deg"] = constants::deg(alpha);
  details["h_alpha"] = h;
  details["eps_n"] = eps_n;
  details["bound_theorem"] = b_thm;
  details["bound_23"] = b_23;
  details["ln2_over_alpha_ln_inv_alpha"] = scale;
  const LfsT lfs(in.mesh);
  const Rational zero(0), one(1);
  std::size_t items = 0, fails_thm = 0, fails_23 = 0, undecided = 0, queries = 0;
  Json spokes = Json::array();
  double min_lo = kInf, min_hi = kInf;
  std::size_t min_i = 0;
  // Stop as soon as the claim is decided; the smallest spoke is refined afterwards for the report.
  const auto stop = [&](double lo, double hi) { return lo >= need_hi || hi < need_lo; };
  for (std::size_t i = 0; i <= s.n / 2; ++i) {
    const EdgeIntegral I = integrate_inverse_lfs_t(lfs, s.p, s.q[i], zero, one, stop, kMaxCells732);
    ++items;
    queries += I.queries;
    const bool thm_fail = I.hi < Bt.lo, thm_holds = I.lo >= Bt.hi;
    const bool f23 = I.hi < B23.lo, h23 = I.lo >= B23.hi;
    fails_thm += thm_fail;
    fails_23 += f23;
    undecided += (!thm_fail && !thm_holds) || (!f23 && !h23);
    spokes.push_back(Json{{"i", i}, {"lo", I.lo}, {"hi", I.hi}, {"cells", I.cells}});
    if (I.lo < min_lo || (I.lo == min_lo && I.hi < min_hi)) {  // the worst: smallest lower end
      min_hi = I.hi;
      min_lo = I.lo;
      min_i = i;
    }
  }
  // The smallest integral, for the report: refine the spoke with the smallest lower end to 3%
  // until that spoke stays the smallest. Then min_i I_i lies in
  // [min over spokes of lo, hi of the chosen spoke], both rigorous. Never changes a decision.
  std::vector<double> lo_of(items), hi_of(items);
  std::vector<char> refined(items, 0);
  for (std::size_t i = 0; i < items; ++i) {
    lo_of[i] = spokes[i]["lo"].get<double>();
    hi_of[i] = spokes[i]["hi"].get<double>();
  }
  for (std::size_t round = 0; round < items; ++round) {
    const std::size_t i = static_cast<std::size_t>(std::min_element(lo_of.begin(), lo_of.end()) - lo_of.begin());
    if (refined[i]) break;
    const EdgeIntegral I = integrate_inverse_lfs_t(
        lfs, s.p, s.q[i], zero, one, [](double lo, double hi) { return hi - lo <= 0.03 * lo; }, kMaxCells732);
    queries += I.queries;
    lo_of[i] = std::max(lo_of[i], I.lo);
    hi_of[i] = std::min(hi_of[i], I.hi);
    refined[i] = 1;
  }
  min_i = static_cast<std::size_t>(std::min_element(hi_of.begin(), hi_of.end()) - hi_of.begin());
  for (std::size_t i = 0; i < items; ++i) {
    if (refined[i] && hi_of[i] <= hi_of[min_i]) min_i = i;
  }
  min_lo = *std::min_element(lo_of.begin(), lo_of.end());
  min_hi = hi_of[min_i];
  details["items"] = items;
  details["failures_theorem"] = fails_thm;
  details["failures_23"] = fails_23;
  details["undecided"] = undecided;
  details["lfs_queries"] = queries;
  details["bound_slack_relative"] = kBoundSlack;
  details["spokes"] = spokes;
  r.worst = Json{{"spoke", min_i}, {"integral_lo", min_lo}, {"integral_hi", min_hi}, {"bound_theorem", b_thm},
                 {"bound_23", b_23}, {"integral_over_ln2_inv_alpha_ln_inv_alpha", min_lo / scale}};
  r.witness = Json{{"p", vertex_json(in.mesh, s.p)}, {"q_i", vertex_json(in.mesh, s.q[min_i])}, {"i", min_i}};
  r.details = details;
  r.passed = fails_thm == 0 && fails_23 == 0 && undecided == 0;
  char buf[260];
  std::snprintf(buf, sizeof buf,
                "%s; n = %zu, smallest int_p^q_i 1/lfs_T in [%.6g, %.6g] (i = %zu) vs bounds %.6g (theorem, eps_n = "
                "%.3g) and %.6g ((23)); ratio to ln2 (1/a) ln(1/a) >= %.4g",
                (fails_thm + fails_23) > 0 ? "FAILS" : (undecided > 0 ? "UNDECIDED" : "holds"), s.n, min_lo, min_hi,
                min_i, b_thm, eps_n, b_23, min_lo / scale);
  r.summary = buf;
  return r;
}

}  // namespace drlab::verify
