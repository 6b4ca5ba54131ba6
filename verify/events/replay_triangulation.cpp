#include "verify/events/replay_triangulation.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <deque>
#include <exception>
#include <vector>

#include "verify/exact.h"

namespace drlab::verify {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
struct VInfo {
  Index id = kNoIndex;
  bool split = false;  // a split point: its only constrained edges are its two pieces
};
// d: 0 in Ω, 1 outside, -1 not known yet (a face an insertion made), -2 being searched.
struct FInfo {
  signed char d = -1;
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VInfo, K>;
using Fbb = CGAL::Triangulation_face_base_with_info_2<FInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbb>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Constraints that cross are an exception (No_constraint_intersection_requiring_constructions_tag),
// never a constructed point: the replay then says it cannot decide.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::No_constraint_intersection_requiring_constructions_tag>;
using FH = Cdt::Face_handle;
using VH = Cdt::Vertex_handle;

constexpr std::size_t kTieBudget = 4096;  // faces a tie search may visit

}  // namespace

struct ReplayTriangulation::Impl {
  Cdt cdt;
  std::vector<VH> vh;
  bool ok = true;
  std::string error;

  Point2 pt(VH v) const { return {v->point().x(), v->point().y()}; }

  // The face's Ω flag, learnt from its region when not known: a search across unconstrained
  // edges to a face that knows it (or to the infinite face: outside). -1 when the region has no
  // such face.
  int resolve(FH f) {
    if (cdt.is_infinite(f)) return 1;
    if (f->info().d >= 0) return f->info().d;
    std::vector<FH> seen{f};
    f->info().d = -2;
    int found = -1;
    for (std::size_t k = 0; k < seen.size() && found < 0; ++k) {
      const FH g = seen[k];
      for (int i = 0; i < 3 && found < 0; ++i) {
        if (g->is_constrained(i)) continue;
        const FH h = g->neighbor(i);
        if (cdt.is_infinite(h)) {
          found = 1;
        } else if (h->info().d >= 0) {
          found = h->info().d;
        } else if (h->info().d == -1) {
          h->info().d = -2;
          seen.push_back(h);
        }
      }
    }
    for (const FH g : seen) g->info().d = static_cast<signed char>(found);
    return found;
  }

  // Marks the whole region of f (faces reachable without crossing a constraint) with d.
  void flood(FH f, signed char d) {
    if (cdt.is_infinite(f) || f->info().d == d) return;
    std::vector<FH> stack{f};
    f->info().d = d;
    while (!stack.empty()) {
      const FH g = stack.back();
      stack.pop_back();
      for (int i = 0; i < 3; ++i) {
        if (g->is_constrained(i)) continue;
        const FH h = g->neighbor(i);
        if (cdt.is_infinite(h) || h->info().d == d) continue;
        h->info().d = d;
        stack.push_back(h);
      }
    }
  }

  // The faces incident to v that do not know their flag get d (d >= 0).
  void set_star(VH v, int d) {
    if (d < 0) return;
    auto fc = cdt.incident_faces(v), done = fc;
    if (fc == nullptr) return;
    do {
      if (!cdt.is_infinite(fc) && fc->info().d < 0) fc->info().d = static_cast<signed char>(d);
    } while (++fc != done);
  }

  // The faces left and right of the directed edge x -> y (when it is an edge) get l and r when
  // they do not know their flag.
  void set_sides(VH x, VH y, int l, int r) {
    FH f;
    int i = 0;
    if (!cdt.is_edge(x, y, f, i)) return;
    FH left = f, right = f->neighbor(i);
    if (f->vertex(Cdt::ccw(i)) != x) std::swap(left, right);
    if (!cdt.is_infinite(left) && left->info().d < 0 && l >= 0) left->info().d = static_cast<signed char>(l);
    if (!cdt.is_infinite(right) && right->info().d < 0 && r >= 0) right->info().d = static_cast<signed char>(r);
  }

  // Slivers of rounding: a face (x, v, y) whose two edges at the split point v are its pieces
  // (constrained, on one input segment) and whose third edge xy is not. v lies on the segment
  // xy up to a rounding, so the face has all but no area, and the engine's triangulation, which
  // splits edges where it splits segments, never has it: xy is flipped away (v and the apex
  // across xy lie on opposite sides of xy, x and y on opposite sides of the line from v to that
  // apex, so the flip is valid); both new faces lie on the apex's side and take its flag.
  void remove_slivers(VH v) {
    for (int round = 0; round < 16; ++round) {
      bool flipped = false;
      auto fc = cdt.incident_faces(v), done = fc;
      do {
        if (cdt.is_infinite(fc)) continue;
        const int k = fc->index(v);
        if (!fc->is_constrained(Cdt::ccw(k)) || !fc->is_constrained(Cdt::cw(k)) || fc->is_constrained(k)) continue;
        const FH h = fc->neighbor(k);
        if (cdt.is_infinite(h)) continue;
        const VH z = h->vertex(h->index(fc)), x = fc->vertex(Cdt::ccw(k)), y = fc->vertex(Cdt::cw(k));
        if (exact::orient(pt(v), pt(z), pt(x)) * exact::orient(pt(v), pt(z), pt(y)) >= 0) continue;
        const int d = resolve(h);
        FH f = fc;
        cdt.flip(f, k);
        auto gc = cdt.incident_faces(v), gdone = gc;
        do {
          if (!cdt.is_infinite(gc) && gc->has_vertex(z)) gc->info().d = static_cast<signed char>(d);
        } while (++gc != gdone);
        flipped = true;
        break;
      } while (++fc != done);
      if (!flipped) return;
    }
  }

  // Lawson's flips about v (exact incircle): every unconstrained edge opposite v made locally
  // Delaunay, as an insertion restores the constrained Delaunay property; the flips above (the
  // edge ab, slivers), which are topological, are followed by these. Every flip keeps v a corner
  // of both new faces, so the split chain is never touched; both faces of a flipped edge lie in
  // one region and keep its flag.
  void lawson(VH v) {
    std::vector<FH> stack;
    auto fc = cdt.incident_faces(v), done = fc;
    do {
      stack.push_back(fc);
    } while (++fc != done);
    for (std::size_t guard = 0; !stack.empty() && guard < (1u << 22); ++guard) {
      FH f = stack.back();
      stack.pop_back();
      if (cdt.is_infinite(f) || !f->has_vertex(v)) continue;
      const int k = f->index(v);
      if (f->is_constrained(k)) continue;
      const FH h = f->neighbor(k);
      if (cdt.is_infinite(h)) continue;
      const Point2 a = pt(f->vertex(0)), b = pt(f->vertex(1)), c = pt(f->vertex(2));
      const Point2 w = pt(h->vertex(h->index(f)));
      if (exact::incircle(a, b, c, w) <= 0) continue;
      const signed char d = f->info().d >= 0 ? f->info().d : h->info().d;
      cdt.flip(f, k);
      f->info().d = d;
      h->info().d = d;
      stack.push_back(f);
      stack.push_back(h);
    }
  }

  bool fail(const std::string& why) {
    ok = false;
    if (error.empty()) error = why;
    return false;
  }

  // Does the open segment uw meet the open triangle t (counter-clockwise)? Exact: they are
  // disjoint iff a line through an edge of t, or the line uw, separates them (closed sides).
  static bool segment_meets_interior(const Point2& u, const Point2& w, const Point2 (&t)[3]) {
    for (int k = 0; k < 3; ++k) {
      const Point2& p = t[k];
      const Point2& q = t[(k + 1) % 3];
      if (exact::orient(p, q, u) <= 0 && exact::orient(p, q, w) <= 0) return false;
    }
    const int s0 = exact::orient(u, w, t[0]), s1 = exact::orient(u, w, t[1]), s2 = exact::orient(u, w, t[2]);
    if (s0 >= 0 && s1 >= 0 && s2 >= 0) return false;
    if (s0 <= 0 && s1 <= 0 && s2 <= 0) return false;
    return true;
  }
  // Do the open triangles g and t (both counter-clockwise) meet? Separating axes: the edges'
  // lines of both.
  static bool interiors_meet(const Point2 (&g)[3], const Point2 (&t)[3]) {
    const auto separated = [](const Point2 (&a)[3], const Point2 (&b)[3]) {
      for (int k = 0; k < 3; ++k) {
        const Point2& p = a[k];
        const Point2& q = a[(k + 1) % 3];
        if (exact::orient(p, q, b[0]) <= 0 && exact::orient(p, q, b[1]) <= 0 && exact::orient(p, q, b[2]) <= 0) {
          return true;
        }
      }
      return false;
    };
    return !separated(g, t) && !separated(t, g);
  }
  void face_points(FH f, Point2 (&out)[3]) const {
    for (int k = 0; k < 3; ++k) out[k] = pt(f->vertex(k));
  }
};

ReplayTriangulation::ReplayTriangulation() : impl_(std::make_unique<Impl>()) {}
ReplayTriangulation::~ReplayTriangulation() = default;
bool ReplayTriangulation::ok() const { return impl_->ok; }
const std::string& ReplayTriangulation::error() const { return impl_->error; }

bool ReplayTriangulation::build(const std::vector<Point2>& points, const std::vector<std::pair<Index, Index>>& segments,
                                const std::vector<Point2>& holes) {
  Impl& m = *impl_;
  try {
    FH hint;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const VH v = m.cdt.insert(K::Point_2(points[i].x, points[i].y), hint);
      if (v->info().id != kNoIndex) return m.fail("input point " + std::to_string(i) + " coincides with another");
      v->info().id = static_cast<Index>(i);
      m.vh.push_back(v);
      hint = v->face();
    }
    for (const auto& [a, b] : segments) {
      if (a >= m.vh.size() || b >= m.vh.size()) return m.fail("an input segment names a point that is not an input point");
      m.cdt.insert_constraint(m.vh[a], m.vh[b]);
    }
  } catch (const std::exception& e) {
    return m.fail(std::string("CGAL refused the input: ") + e.what());
  }
  for (auto f = m.cdt.all_faces_begin(); f != m.cdt.all_faces_end(); ++f) f->info().d = -1;
  // Outside: the region of the unbounded face, and the region of each hole seed.
  for (auto f = m.cdt.all_faces_begin(); f != m.cdt.all_faces_end(); ++f) {
    if (!m.cdt.is_infinite(f)) continue;
    for (int i = 0; i < 3; ++i) {
      const FH h = f->neighbor(i);
      if (!f->is_constrained(i) && !m.cdt.is_infinite(h)) m.flood(h, 1);
    }
  }
  for (const Point2& s : holes) {
    Cdt::Locate_type lt;
    int li = 0;
    const FH f = m.cdt.locate(K::Point_2(s.x, s.y), lt, li);
    // A seed on a segment or a vertex removes nothing (input_domain.h: kOnSegment).
    if (lt == Cdt::FACE || (lt == Cdt::EDGE && !f->is_constrained(li))) m.flood(f, 1);
  }
  for (auto f = m.cdt.finite_faces_begin(); f != m.cdt.finite_faces_end(); ++f) {
    if (f->info().d < 0) f->info().d = 0;
  }
  return true;
}

bool ReplayTriangulation::insert(Index id, const Point2& p, Index near) {
  Impl& m = *impl_;
  if (!m.ok) return false;
  if (id != m.vh.size()) return m.fail("point " + std::to_string(id) + " is not the next id");
  try {
    Cdt::Locate_type lt;
    int li = 0;
    const FH f = near < m.vh.size() ? m.cdt.locate(K::Point_2(p.x, p.y), lt, li, m.vh[near]->face())
                                    : m.cdt.locate(K::Point_2(p.x, p.y), lt, li);
    int d = -1;
    if (lt == Cdt::FACE || (lt == Cdt::EDGE && !f->is_constrained(li))) d = m.resolve(f);
    const VH v = m.cdt.insert(K::Point_2(p.x, p.y), lt, f, li);
    if (v->info().id != kNoIndex) return m.fail("point " + std::to_string(id) + " coincides with point " + std::to_string(v->info().id));
    v->info().id = id;
    m.vh.push_back(v);
    m.set_star(v, d);  // off the constraints its star lies in one region
  } catch (const std::exception& e) {
    return m.fail(std::string("CGAL refused point ") + std::to_string(id) + ": " + e.what());
  }
  return true;
}

bool ReplayTriangulation::split(Index a, Index b, Index id, const Point2& p) {
  Impl& m = *impl_;
  if (!m.ok) return false;
  if (id != m.vh.size() || a >= m.vh.size() || b >= m.vh.size()) return m.fail("split names ids out of order");
  const VH va = m.vh[a], vb = m.vh[b];
  try {
    FH f;
    int i = 0;
    if (!m.cdt.is_edge(va, vb, f, i) || !f->is_constrained(i)) {
      // Say why: a committed point on it (the constraint was split there), or not.
      std::string on;
      for (auto w = m.cdt.finite_vertices_begin(); w != m.cdt.finite_vertices_end() && on.empty(); ++w) {
        const Point2 q = m.pt(w), pa = m.pt(va), pb = m.pt(vb);
        if (w->info().id == a || w->info().id == b || exact::orient(pa, pb, q) != 0) continue;
        if (exact::dot_sign(pa, pb, pa, q) > 0 && exact::dot_sign(pb, pa, pb, q) > 0) on = std::to_string(w->info().id);
      }
      return m.fail("subsegment " + std::to_string(a) + "-" + std::to_string(b) + " is not a constrained edge" +
                    (on.empty() ? std::string(" (is_edge " + std::to_string(m.cdt.is_edge(va, vb, f, i)) + ")")
                                : " (committed point " + on + " lies on it exactly)"));
    }
    FH left = f, right = f->neighbor(i);
    if (f->vertex(Cdt::ccw(i)) != va) std::swap(left, right);
    const int l = m.resolve(left), r = m.resolve(right);
    // ab stops being a constraint without CGAL's Delaunay-restoring flips
    // (Constrained_Delaunay_triangulation_2::remove_constrained_edge): those would flip faces of
    // the two sides of ab into each other, and a flipped face keeps its flag. The new point, next
    // to ab, then removes ab by its own flips (all of them faces of its star).
    {
      const FH g = f->neighbor(i);
      f->set_constraint(i, false);
      g->set_constraint(g->index(f), false);
    }
    Cdt::Locate_type lt;
    int li = 0;
    const FH at = m.cdt.locate(K::Point_2(p.x, p.y), lt, li, left);
    const VH v = m.cdt.insert(K::Point_2(p.x, p.y), lt, at, li);
    if (v->info().id != kNoIndex) return m.fail("point " + std::to_string(id) + " coincides with point " + std::to_string(v->info().id));
    v->info().id = id;
    m.vh.push_back(v);
    // A split point a rounding off the line ab may leave ab an edge (its circumcircle test
    // against p not strictly inside): a sliver a, p, b that the engine's triangulation, which
    // splits the edge ab at p, never has. It is flipped away (p and the apex across ab lie on
    // opposite sides of ab, and a, b on opposite sides of p's line to it: the flip is valid).
    {
      FH g;
      int j = 0;
      if (m.cdt.is_edge(va, vb, g, j) && !m.cdt.is_infinite(g) && !m.cdt.is_infinite(g->neighbor(j))) {
        const FH h = g->neighbor(j);
        const VH x = g->vertex(j), y = h->vertex(h->index(g));
        const Point2 px = m.pt(x), py = m.pt(y), pa = m.pt(va), pb = m.pt(vb);
        if ((x == v || y == v) && exact::orient(px, py, pa) * exact::orient(px, py, pb) < 0) m.cdt.flip(g, j);
      }
    }
    // The engine splits the edge ab at p whatever side of the line ab p rounds to; here the
    // constraints force the edges a-p and p-b in (removing what crosses them, and restoring the
    // constrained Delaunay property), when p's own insertion has not made them.
    m.cdt.insert_constraint(va, v);
    m.cdt.insert_constraint(v, vb);
    {
      FH g;
      int j = 0;
      const bool ea = m.cdt.is_edge(va, v, g, j), eb = m.cdt.is_edge(v, vb, g, j);
      if (!ea || !eb) {
        return m.fail("the split point " + std::to_string(id) + " of " + std::to_string(a) + "-" + std::to_string(b) +
                      " is not joined to " + (ea ? "" : std::to_string(a) + " ") + (eb ? "" : std::to_string(b)) +
                      " (located " + std::to_string(static_cast<int>(lt)) + ", orient " +
                      std::to_string(exact::orient(m.pt(va), m.pt(vb), p)) + ")");
      }
    }
    // The new chain a -> id -> b has the old left side on its left: around the new point, the
    // faces counter-clockwise from the edge to b up to the edge to a are on it, the others on the
    // right (set, not only filled in: the star's faces are flipped ones).
    auto fc = m.cdt.incident_faces(v), done = fc;
    bool on_left = false;  // (l or r may be -1: that side then learns its flag from its region)
    // Start at the face whose first edge ccw from v goes to b.
    for (int guard = 0; guard < 1 << 20; ++guard, ++fc) {
      const int k = fc->index(v);
      if (fc->vertex(Cdt::ccw(k)) == vb) break;
      if (guard > 0 && fc == done) return m.fail("the split point's star has no edge to " + std::to_string(b));
    }
    done = fc;
    on_left = true;
    do {
      const int k = fc->index(v);
      if (!m.cdt.is_infinite(fc)) fc->info().d = static_cast<signed char>(on_left ? l : r);
      if (fc->vertex(Cdt::cw(k)) == va) on_left = false;  // the last face before the edge to a
    } while (++fc != done);
    v->info().split = true;
    m.remove_slivers(v);
    if (va->info().split) m.remove_slivers(va);
    if (vb->info().split) m.remove_slivers(vb);
    m.lawson(v);
    m.lawson(va);
    m.lawson(vb);

  } catch (const std::exception& e) {
    return m.fail(std::string("CGAL refused the split at point ") + std::to_string(id) + ": " + e.what());
  }
  return true;
}

ReplayTriangulation::Location ReplayTriangulation::locate(const Point2& p, Index near) const {
  Impl& m = *impl_;
  Location out;
  Cdt::Locate_type lt;
  int li = 0;
  const FH f = near < m.vh.size() ? m.cdt.locate(K::Point_2(p.x, p.y), lt, li, m.vh[near]->face())
                                  : m.cdt.locate(K::Point_2(p.x, p.y), lt, li);
  switch (lt) {
    case Cdt::VERTEX: out.where = Where::Vertex; break;
    case Cdt::FACE: out.where = Where::Face; out.in_domain = m.resolve(f) == 0 ? 1 : (m.resolve(f) < 0 ? -1 : 0); break;
    case Cdt::EDGE: {
      const int d1 = m.resolve(f), d2 = m.resolve(f->neighbor(li));
      if (f->is_constrained(li)) {
        out.where = Where::ConstrainedEdge;
        out.in_domain = (d1 == 0 || d2 == 0) ? 1 : (d1 < 0 || d2 < 0 ? -1 : 0);
        out.both_in = (d1 == 0 && d2 == 0) ? 1 : (d1 < 0 || d2 < 0 ? -1 : 0);
      } else {
        out.where = Where::Edge;
        out.in_domain = d1 == 0 ? 1 : (d1 < 0 ? -1 : 0);
      }
      break;
    }
    default: out.where = Where::OutsideHull; out.in_domain = 0; break;
  }
  return out;
}

ReplayTriangulation::Present ReplayTriangulation::present(Index a, Index b, Index c) const {
  Impl& m = *impl_;
  Present out;
  if (!m.ok) {
    out.presence = Presence::Undecided;
    out.why = "the replay's triangulation failed: " + m.error;
    return out;
  }
  if (a >= m.vh.size() || b >= m.vh.size() || c >= m.vh.size()) {
    out.why = "a corner is not committed";
    return out;
  }
  VH v[3] = {m.vh[a], m.vh[b], m.vh[c]};
  Point2 t[3] = {m.pt(v[0]), m.pt(v[1]), m.pt(v[2])};
  const int o = exact::orient(t[0], t[1], t[2]);
  if (o == 0) {
    out.why = "its corners are collinear";
    return out;
  }
  if (o < 0) {
    std::swap(v[1], v[2]);
    std::swap(t[1], t[2]);
  }
  FH f;
  if (m.cdt.is_face(v[0], v[1], v[2], f)) {
    out.presence = Presence::Face;
    const int d = m.resolve(f);
    out.in_domain = d == 0 ? 1 : (d < 0 ? -1 : 0);
    return out;
  }
  // Not this triangulation's face: a cocircular tie, or absent. Search the faces meeting its
  // interior (connected through the edges that meet it), from those around its first corner.
  std::vector<FH> seen;
  auto fc = m.cdt.incident_faces(v[0]), done = fc;
  do {
    if (m.cdt.is_infinite(fc)) continue;
    Point2 g[3];
    m.face_points(fc, g);
    if (Impl::interiors_meet(g, t)) {
      seen.push_back(fc);
      break;
    }
  } while (++fc != done);
  if (seen.empty()) {
    out.why = "it leaves the triangulated hull at its corner " + std::to_string(a);
    return out;
  }
  int domain = -2;
  for (std::size_t k = 0; k < seen.size(); ++k) {
    if (k >= kTieBudget) {
      out.presence = Presence::Undecided;
      out.why = "the tie search exceeded its budget of " + std::to_string(kTieBudget) + " faces";
      return out;
    }
    const FH g = seen[k];
    Point2 gp[3];
    m.face_points(g, gp);
    for (int i = 0; i < 3; ++i) {
      const VH x = g->vertex(i);
      if (x == v[0] || x == v[1] || x == v[2]) continue;
      if (exact::incircle(t[0], t[1], t[2], gp[i]) != 0) {
        out.why = "face " + std::to_string(g->vertex(0)->info().id) + "," + std::to_string(g->vertex(1)->info().id) + "," +
                  std::to_string(g->vertex(2)->info().id) + " of the constrained Delaunay triangulation overlaps it and "
                  "is not cocircular with it";
        return out;
      }
    }
    const int d = m.resolve(g);
    if (domain == -2) domain = d;
    for (int i = 0; i < 3; ++i) {
      const Point2 u = m.pt(g->vertex(Cdt::ccw(i))), w = m.pt(g->vertex(Cdt::cw(i)));
      if (!Impl::segment_meets_interior(u, w, t)) continue;
      if (g->is_constrained(i)) {
        out.why = "the current subsegment " + std::to_string(g->vertex(Cdt::ccw(i))->info().id) + "-" +
                  std::to_string(g->vertex(Cdt::cw(i))->info().id) + " crosses it";
        return out;
      }
      const FH h = g->neighbor(i);
      if (m.cdt.is_infinite(h)) {
        out.why = "it leaves the convex hull of the committed points";
        return out;
      }
      if (std::find(seen.begin(), seen.end(), h) == seen.end()) seen.push_back(h);
    }
  }
  out.presence = Presence::Tie;
  out.in_domain = domain == 0 ? 1 : (domain < 0 ? -1 : 0);
  return out;
}

void ReplayTriangulation::for_each_domain_face(const std::function<void(const Index (&)[3], bool tied)>& fn) const {
  Impl& m = *impl_;
  for (auto f = m.cdt.finite_faces_begin(); f != m.cdt.finite_faces_end(); ++f) {
    if (m.resolve(f) != 0) continue;
    Point2 g[3];
    m.face_points(f, g);
    bool tied = false;
    for (int i = 0; i < 3 && !tied; ++i) {
      if (f->is_constrained(i)) continue;
      const FH h = f->neighbor(i);
      if (m.cdt.is_infinite(h)) continue;
      tied = exact::incircle(g[0], g[1], g[2], m.pt(h->vertex(h->index(f)))) == 0;
    }
    const Index ids[3] = {f->vertex(0)->info().id, f->vertex(1)->info().id, f->vertex(2)->info().id};
    fn(ids, tied);
  }
}

void ReplayTriangulation::for_each_constrained_edge(const std::function<void(Index, Index, Index, Index)>& fn) const {
  Impl& m = *impl_;
  for (auto e = m.cdt.finite_edges_begin(); e != m.cdt.finite_edges_end(); ++e) {
    const FH f = e->first;
    const int i = e->second;
    if (!f->is_constrained(i)) continue;
    const FH h = f->neighbor(i);
    const Index a = f->vertex(Cdt::ccw(i))->info().id, b = f->vertex(Cdt::cw(i))->info().id;
    const Index x = m.cdt.is_infinite(f) ? kNoIndex : f->vertex(i)->info().id;
    const Index y = m.cdt.is_infinite(h) ? kNoIndex : h->vertex(h->index(f))->info().id;
    fn(a, b, x, y);
  }
}

std::size_t ReplayTriangulation::faces_with_unknown_domain() const {
  Impl& m = *impl_;
  std::size_t n = 0;
  for (auto f = m.cdt.finite_faces_begin(); f != m.cdt.finite_faces_end(); ++f) n += m.resolve(f) < 0;
  return n;
}

}  // namespace drlab::verify
