// What the Chapter VII checks of this folder share (internal to verify/theorems/): the rounding
// policy, the hypotheses (a maximal triangulation), whirl bounds, vertex fans, the spiral mesh.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "verify/hypotheses/constants.h"
#include "verify/mesh/mesh_topology.h"
#include "verify/lfs/outward.h"
#include "verify/lfs/rounded.h"

#include "verify/theorems/theorem_support.h"
#include "verify/theorems/theorems_ch7.h"

namespace drlab::verify {
struct ExactMinAngle;  // verify/theorems/exact_alpha.h
}  // namespace drlab::verify

namespace drlab::verify::chapter7 {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Rounding policy. Every length, dot and cross product is an exact rational; what is not is
// the comparison with a transcendental bound (logs, powers of 2 cos alpha, h_alpha).
//  * Lemma 7.0.5 is decided exactly, with no slack (chapter7.cpp: a double filter with a proven
//    error bound, an exact equality test for angle ef = k alpha, MPFR intervals; undecided
//    otherwise);
//  * Theorems 7.2.2 and 7.3.2 compare a rigorous enclosure of the integral with a rigorous
//    enclosure of the bound (ch7_bounds.cpp: MPFR intervals at 128 bits, at the minimum angle
//    found and enclosed exactly, verify/theorems/exact_alpha.h): a claim holds when the one
//    clears the other, and is "undecided" (a failure: a check never passes what it could not
//    decide) when they overlap after the cell budget. No slack.
struct BoundInterval {
  double lo, hi;
};
// min{(18), (19)} of Theorem 7.2.2 at the mesh's minimum angle, (18) only where h_alpha > 0
// (decided exactly: 4 cos^2 alpha > 1); [-inf, +inf] for no triangle.
BoundInterval enclose_whirl_bound(const ExactMinAngle& a);
// Theorem 7.3.2's two lower bounds on the spiral mesh on n (alpha = pi/n): the theorem's
// (1 - eps_n) ln 2 (1/alpha) ln(1/alpha) and the proof's (23), (h_alpha - 5) ln(1/alpha).
struct SpiralBoundEnclosures {
  BoundInterval theorem, proof_23;
};
SpiralBoundEnclosures enclose_spiral_lower_bounds(std::size_t n);

// One ulp down / up: verify/lfs/outward.h's inline bit-pattern step (the same doubles as
// std::nextafter toward -inf / +inf, without the libm call).
using outward::down;
using outward::rational_down;
using outward::rational_up;
using outward::up;


inline Json vertex_json(const TriMesh& m, Index v) {
  return Json{{"vertex", static_cast<long long>(v) + m.first_index}, {"at", {m.points[v].x, m.points[v].y}}};
}

// atan2(|approx(cross)|, approx(dot)) of the exact cross and dot products at r, bit for bit:
// verify/lfs/rounded.h computes the exact values correctly rounded without GMP.
inline double corner_angle(const Point2& r, const Point2& p, const Point2& q) { return rounded::corner_angle(r, p, q); }

// The first hypothesis every Chapter VII statement shares: T is a triangulation (the basic
// complex check: a simplicial complex of counter-clockwise triangles covering the domain).
inline std::string triangulation_not_met(const Report& basic, const TriMesh& mesh) {
  const CheckResult* c = basic.find("complex");
  if (c == nullptr || !c->passed) return "T is a triangulation (the complex check failed)";
  if (mesh.triangles.empty()) return "T is a triangulation (no triangles)";
  return "";
}

// Chapter VII's standing assumption: T is maximal, no edge can be added without crossing one.
// For a triangulated region that is a single boundary loop turning left (or straight) at every
// boundary vertex: a convex polygon, no holes. Returns "" when it holds.
inline std::string maximality_not_met(const TriMesh& mesh, const MeshTopology& topo) {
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
inline double whirl_bound(double alpha) {
  const double b19 = constants::whirl_bound_19(alpha);
  const double b18 = constants::h_alpha(alpha) > 0 ? constants::whirl_bound_18(alpha) : kInf;
  return std::isfinite(b18) ? std::min(b18, b19) : b19;
}


// The spokes of v in counter-clockwise order, one list per fan; closed fans flagged.
struct Fan {
  std::vector<Index> spokes;  // far endpoints
  bool closed = false;
};
inline std::vector<Fan> fans_of(const MeshTopology& topo, Index v) {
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
inline Spiral recognise_spiral(const TriMesh& mesh) {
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

}  // namespace drlab::verify::chapter7
