// PSLG validation (see validate.h). The checks run in a fixed order; each works on the
// items that survived the earlier ones (a segment with a missing endpoint is not tested
// for crossings, a duplicate segment is not also reported as an overlap), so that every
// defect is reported once, by its most specific name.
#include "engine/kernel/validate.h"

#include <algorithm>
#include <optional>
#include <charconv>
#include <cstdint>
#include <cmath>
#include <iterator>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include "engine/kernel/predicates.h"

namespace drlab::kernel {

namespace {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using BBox = bg::model::box<BPoint>;
using BoxEntry = std::pair<BBox, Index>;
using PointEntry = std::pair<BPoint, Index>;

// Shortest text that reads back as the same double: exact, and short in messages.
std::string num(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

// Built by appending: GCC 12 warns falsely (-Wrestrict) on "(" + std::string&&.
std::string coords(const Point2& p) {
  std::string s(1, '(');
  s.append(num(p.x)).append(", ").append(num(p.y)).append(1, ')');
  return s;
}

bool finite(const Point2& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// Names items as the file numbers them, with their lines, and feeds the Diagnostics.
class Reporter {
 public:
  Reporter(const Pslg& g, const SourceMap& where, Diagnostics& out)
      : g_(g),
        where_(where),
        out_(out),
        file_(where.file.empty() ? "<in-memory PSLG>" : where.file),
        point_file_(where.point_file.empty() ? file_ : where.point_file) {}

  int point_line(Index i) const { return line_of(where_.point_lines, i); }
  int segment_line(Index s) const { return line_of(where_.segment_lines, s); }
  int hole_line(Index h) const { return line_of(where_.hole_lines, h); }

  std::string id(std::size_t i) const { return std::to_string(static_cast<long long>(i) + g_.first_index); }
  std::string endpoint_id(Index v) const { return v == kNoIndex ? "none" : id(v); }
  std::string vertex(Index v) const { return "vertex " + id(v); }
  // "segment 7 (vertices 3-9)", or with the line of a second item: "(vertices 3-9, line 45)"
  std::string segment(Index s, bool with_line = false) const {
    const Segment& seg = g_.segments[s];
    std::string text = "segment " + id(s) + " (vertices " + endpoint_id(seg.a) + "-" + endpoint_id(seg.b);
    if (with_line) text += line_suffix(segment_line(s));
    return text + ")";
  }
  // The same in a message reported at a point (report_point): when the points came from
  // another file, the segment's line says which file it is in.
  std::string segment_from_point_file(Index s) const {
    if (point_file_ == file_ || segment_line(s) <= 0) return segment(s, true);
    const Segment& seg = g_.segments[s];
    return "segment " + id(s) + " (vertices " + endpoint_id(seg.a) + "-" + endpoint_id(seg.b) + ", " + file_ + " line " +
           std::to_string(segment_line(s)) + ")";
  }
  // "vertex 3 (line 5)" for a second item, in a message reported at a point (report_point)
  std::string vertex_with_line(Index v) const {
    const int line = point_line(v);
    return line > 0 ? vertex(v) + " (line " + std::to_string(line) + ")" : vertex(v);
  }

  // Building a message costs more than checking; past the cap problems are only counted.
  template <class MakeMessage>
  void report(int line, MakeMessage&& make_message) {
    report_in(file_, line, make_message);
  }
  // A problem located at a point: named at the point's line of the file it was read from.
  template <class MakeMessage>
  void report_point(Index v, MakeMessage&& make_message) {
    report_in(point_file_, point_line(v), make_message);
  }

 private:
  static int line_of(const std::vector<int>& lines, std::size_t i) { return i < lines.size() ? lines[i] : 0; }
  static std::string line_suffix(int line) { return line > 0 ? ", line " + std::to_string(line) : ""; }

  template <class MakeMessage>
  void report_in(const std::string& file, int line, MakeMessage& make_message) {
    if (out_.full()) {
      out_.add(file, line, std::string());
    } else {
      out_.add(file, line, make_message());
    }
  }

  const Pslg& g_;
  const SourceMap& where_;
  Diagnostics& out_;
  std::string file_;
  std::string point_file_;
};

// 1. Arrays that must agree in length (a generator bug, never a file problem).
void check_arrays(const Pslg& g, Reporter& rep) {
  if (!g.point_markers.empty() && g.point_markers.size() != g.points.size()) {
    rep.report(0, [&] {
      return "the PSLG has " + std::to_string(g.point_markers.size()) + " point markers for " +
             std::to_string(g.points.size()) + " points";
    });
  }
  const auto per_point = static_cast<std::size_t>(std::max(g.attributes_per_point, 0));
  if (g.attributes_per_point < 0 || g.point_attributes.size() != g.points.size() * per_point) {
    rep.report(0, [&] {
      return "the PSLG has " + std::to_string(g.point_attributes.size()) + " point attributes for " +
             std::to_string(g.points.size()) + " points with " + std::to_string(g.attributes_per_point) + " each";
    });
  }
}

// 2 and 3. Non-finite coordinates; returns which points are usable for geometry.
std::vector<char> check_finite(const Pslg& g, Reporter& rep) {
  std::vector<char> usable(g.points.size(), 1);
  for (Index i = 0; i < g.points.size(); ++i) {
    if (finite(g.points[i])) continue;
    usable[i] = 0;
    rep.report_point(i, [&] { return rep.vertex(i) + ": coordinates " + coords(g.points[i]) + " are not finite"; });
  }
  for (Index h = 0; h < g.holes.size(); ++h) {
    if (finite(g.holes[h])) continue;
    rep.report(rep.hole_line(h), [&] { return "hole " + rep.id(h) + ": seed " + coords(g.holes[h]) + " is not finite"; });
  }
  for (Index r = 0; r < g.regions.size(); ++r) {
    const Region& reg = g.regions[r];
    if (!finite(reg.seed)) {
      rep.report(0, [&] { return "region " + rep.id(r) + ": seed " + coords(reg.seed) + " is not finite"; });
    }
    if (!std::isfinite(reg.attribute) || !std::isfinite(reg.max_area)) {
      rep.report(0, [&] { return "region " + rep.id(r) + ": attribute or maximum area is not finite"; });
    }
  }
  return usable;
}

// 4. Endpoints that do not exist and zero-length segments; returns which segments
// are proper (two distinct, existing, finite endpoints) and so enter the geometric checks.
std::vector<char> check_segment_ends(const Pslg& g, const std::vector<char>& usable_point, Reporter& rep) {
  const std::size_t n = g.points.size();
  std::vector<char> proper(g.segments.size(), 0);
  for (Index s = 0; s < g.segments.size(); ++s) {
    const Segment& seg = g.segments[s];
    const int line = rep.segment_line(s);
    bool ok = true;
    for (Index v : {seg.a, seg.b}) {
      if (v < n) continue;
      ok = false;
      rep.report(line, [&] {
        return rep.segment(s) + ": endpoint " + rep.endpoint_id(v) + " does not exist (the PSLG has " +
               std::to_string(n) + " vertices)";
      });
      if (seg.a == seg.b) break;  // one report for "3-3" with vertex 3 missing
    }
    if (!ok) continue;
    if (seg.a == seg.b) {
      rep.report(line, [&] { return rep.segment(s) + " has zero length: both endpoints are " + rep.vertex(seg.a); });
      continue;
    }
    if (!usable_point[seg.a] || !usable_point[seg.b]) continue;  // already reported as non-finite
    if (g.points[seg.a] == g.points[seg.b]) {
      rep.report(line, [&] {
        return rep.segment(s) + " has zero length: " + rep.vertex(seg.a) + " and " + rep.vertex(seg.b) +
               " have the same coordinates " + coords(g.points[seg.a]);
      });
      continue;
    }
    proper[s] = 1;
  }
  return proper;
}

// 5. Duplicate points, found by sorting (exact lexicographic order), O(n log n).
void check_duplicate_points(const Pslg& g, const std::vector<char>& usable, Reporter& rep) {
  std::vector<Index> order;
  for (Index i = 0; i < g.points.size(); ++i) {
    if (usable[i]) order.push_back(i);
  }
  std::sort(order.begin(), order.end(), [&](Index a, Index b) {
    if (lex_less(g.points[a], g.points[b])) return true;
    if (lex_less(g.points[b], g.points[a])) return false;
    return a < b;
  });
  std::vector<std::pair<Index, Index>> dups;  // (later vertex, first vertex with its coordinates)
  for (std::size_t k = 1, first = 0; k < order.size(); ++k) {
    if (g.points[order[k]] == g.points[order[first]]) {
      dups.emplace_back(order[k], order[first]);
    } else {
      first = k;
    }
  }
  std::sort(dups.begin(), dups.end());
  for (const auto& [later, earlier] : dups) {
    rep.report_point(later, [&, later = later, earlier = earlier] {
      return rep.vertex(later) + " has the same coordinates " + coords(g.points[later]) + " as " +
             rep.vertex_with_line(earlier);
    });
  }
}

// 6. Segments joining the same two vertices; the later copies leave the geometric checks.
void check_duplicate_segments(const Pslg& g, std::vector<char>& proper, Reporter& rep) {
  using Key = std::tuple<Index, Index, Index>;  // (lower endpoint, higher endpoint, segment)
  std::vector<Key> keys;
  for (Index s = 0; s < g.segments.size(); ++s) {
    if (!proper[s]) continue;
    const Segment& seg = g.segments[s];
    keys.emplace_back(std::min(seg.a, seg.b), std::max(seg.a, seg.b), s);
  }
  std::sort(keys.begin(), keys.end());
  std::vector<std::pair<Index, Index>> dups;  // (later segment, first segment)
  for (std::size_t k = 1, first = 0; k < keys.size(); ++k) {
    if (std::get<0>(keys[k]) == std::get<0>(keys[first]) && std::get<1>(keys[k]) == std::get<1>(keys[first])) {
      dups.emplace_back(std::get<2>(keys[k]), std::get<2>(keys[first]));
    } else {
      first = k;
    }
  }
  std::sort(dups.begin(), dups.end());
  for (const auto& [later, earlier] : dups) {
    proper[later] = 0;
    rep.report(rep.segment_line(later), [&, later = later, earlier = earlier] {
      return rep.segment(later) + " duplicates " + rep.segment(earlier, true);
    });
  }
}

// Counts exact tests and consults the clock every 4096 of them (a clock read costs about as
// much as a few predicate calls).
class DeadlineCheck {
 public:
  explicit DeadlineCheck(const Deadline& d) : deadline_(d) {}
  void tick() {
    if (!deadline_.set() || (++ticks_ & 4095) != 0) return;
    if (deadline_.expired()) throw TimeBudgetExceeded("validate", deadline_.elapsed_s());
  }

 private:
  const Deadline& deadline_;
  std::uint64_t ticks_ = 0;
};

BBox box_of(const Point2& a, const Point2& b) {
  return BBox(BPoint(std::min(a.x, b.x), std::min(a.y, b.y)), BPoint(std::max(a.x, b.x), std::max(a.y, b.y)));
}

// Why two segments that classify() calls Touch meet: the endpoint in the other's interior.
std::string touch_detail(const Pslg& g, Index s, Index t, const Reporter& rep) {
  const Segment& a = g.segments[s];
  const Segment& b = g.segments[t];
  const Point2 &p = g.points[a.a], &q = g.points[a.b], &r = g.points[b.a], &u = g.points[b.b];
  if (in_segment_interior(p, q, r)) return rep.vertex(b.a) + " lies in the interior of segment " + rep.id(s);
  if (in_segment_interior(p, q, u)) return rep.vertex(b.b) + " lies in the interior of segment " + rep.id(s);
  if (in_segment_interior(r, u, p)) return rep.vertex(a.a) + " lies in the interior of segment " + rep.id(t);
  return rep.vertex(a.b) + " lies in the interior of segment " + rep.id(t);
}

// 7. Every pair of proper segments whose boxes meet, decided exactly by classify().
void check_segment_pairs(const Pslg& g, const std::vector<char>& proper, Reporter& rep, DeadlineCheck& clock) {
  std::vector<BoxEntry> entries;
  for (Index s = 0; s < g.segments.size(); ++s) {
    if (proper[s]) entries.emplace_back(box_of(g.points[g.segments[s].a], g.points[g.segments[s].b]), s);
  }
  const bgi::rtree<BoxEntry, bgi::rstar<16>> tree(entries.begin(), entries.end());  // bulk loading
  std::vector<BoxEntry> hits;
  std::vector<Index> partners;
  for (const BoxEntry& entry : entries) {
    const Index s = entry.second;
    hits.clear();
    tree.query(bgi::intersects(entry.first), std::back_inserter(hits));
    partners.clear();
    for (const auto& hit : hits) {
      if (hit.second > s) partners.push_back(hit.second);
    }
    std::sort(partners.begin(), partners.end());
    const Segment& a = g.segments[s];
    for (Index t : partners) {
      clock.tick();
      const Segment& b = g.segments[t];
      const Point2 &p = g.points[a.a], &q = g.points[a.b], &r = g.points[b.a], &u = g.points[b.b];
      const int line = rep.segment_line(s);
      switch (classify(p, q, r, u)) {
        case SegmentRelation::Disjoint:
        case SegmentRelation::ShareEndpoint:  // by index, or via a duplicate point reported in 5
          break;
        case SegmentRelation::Cross:
          rep.report(line, [&] { return rep.segment(s) + " crosses " + rep.segment(t, true); });
          break;
        case SegmentRelation::Touch:
          rep.report(line, [&] {
            return rep.segment(s) + " touches " + rep.segment(t, true) + ": " + touch_detail(g, s, t, rep);
          });
          break;
        case SegmentRelation::Overlap: {
          const bool same = (p == r && q == u) || (p == u && q == r);
          rep.report(line, [&] { return rep.segment(s) + (same ? " coincides with " : " overlaps ") + rep.segment(t, true); });
          break;
        }
      }
    }
  }
}

// 8. Input points in a segment's interior. Endpoints of proper segments are left out:
// such a point lying inside another segment makes the two segments touch or overlap,
// which check 7 has reported already.
void check_points_on_segments(const Pslg& g, const std::vector<char>& usable, const std::vector<char>& proper,
                              Reporter& rep, DeadlineCheck& clock) {
  std::vector<char> is_endpoint(g.points.size(), 0);
  for (Index s = 0; s < g.segments.size(); ++s) {
    if (proper[s]) is_endpoint[g.segments[s].a] = is_endpoint[g.segments[s].b] = 1;
  }
  std::vector<PointEntry> entries;
  for (Index i = 0; i < g.points.size(); ++i) {
    if (usable[i] && !is_endpoint[i]) entries.emplace_back(BPoint(g.points[i].x, g.points[i].y), i);
  }
  if (entries.empty()) return;
  const bgi::rtree<PointEntry, bgi::rstar<16>> tree(entries.begin(), entries.end());
  std::vector<PointEntry> hits;
  std::vector<Index> inside;
  for (Index s = 0; s < g.segments.size(); ++s) {
    if (!proper[s]) continue;
    const Point2& a = g.points[g.segments[s].a];
    const Point2& b = g.points[g.segments[s].b];
    hits.clear();
    tree.query(bgi::intersects(box_of(a, b)), std::back_inserter(hits));
    inside.clear();
    for (const auto& hit : hits) {
      clock.tick();
      if (in_segment_interior(a, b, g.points[hit.second])) inside.push_back(hit.second);
    }
    std::sort(inside.begin(), inside.end());
    for (Index v : inside) {
      rep.report_point(v,
                 [&] { return rep.vertex(v) + " lies in the interior of " + rep.segment_from_point_file(s); });
    }
  }
}

// 9. Hole seeds on a segment (its interior or an endpoint) or at an input point. A seed
// removes the region bounded by segments that contains it; on a segment it lies in no
// region, or in two, and which side it removes is a property of the triangulation the
// engine happens to build (the triangle its point location returns), not of the input.
// Engines and the verifier would disagree (issue #10: a seed on a dangling interior segment
// made cdt, ruppert and cgal remove the whole square, the verifier nothing), so the input is
// rejected and the message says to move the seed into the region it means.
void check_hole_seeds(const Pslg& g, const std::vector<char>& usable, const std::vector<char>& proper, Reporter& rep,
                      DeadlineCheck& clock) {
  if (g.holes.empty()) return;
  // Per seed: the smallest input point at the seed, else the smallest segment with the seed in
  // its interior. With few seeds (a coastline's half dozen lakes) a scan of the points and
  // segments, their boxes first, costs less than building two R-trees for them (it was 5 % of
  // meshing the 50,000-vertex coastline); with many, the trees answer each seed in log time.
  const bool scan = g.holes.size() * (g.points.size() + g.segments.size()) <= 8'000'000;
  std::optional<bgi::rtree<BoxEntry, bgi::rstar<16>>> segments;
  std::optional<bgi::rtree<PointEntry, bgi::rstar<16>>> points;
  if (!scan) {
    std::vector<BoxEntry> entries;
    for (Index s = 0; s < g.segments.size(); ++s) {
      if (proper[s]) entries.emplace_back(box_of(g.points[g.segments[s].a], g.points[g.segments[s].b]), s);
    }
    segments.emplace(entries.begin(), entries.end());
    std::vector<PointEntry> point_entries;
    for (Index i = 0; i < g.points.size(); ++i) {
      if (usable[i]) point_entries.emplace_back(BPoint(g.points[i].x, g.points[i].y), i);
    }
    points.emplace(point_entries.begin(), point_entries.end());
  }
  std::vector<BoxEntry> hits;
  std::vector<PointEntry> point_hits;
  for (Index h = 0; h < g.holes.size(); ++h) {
    const Point2& seed = g.holes[h];
    if (!finite(seed)) continue;  // reported by check 3
    Index vertex = kNoIndex;
    if (scan) {
      for (Index i = 0; i < g.points.size() && vertex == kNoIndex; ++i) {
        if (usable[i] && g.points[i] == seed) vertex = i;
      }
    } else {
      const BPoint at(seed.x, seed.y);
      point_hits.clear();
      points->query(bgi::intersects(at), std::back_inserter(point_hits));
      for (const auto& hit : point_hits) {
        if (g.points[hit.second] == seed) vertex = std::min(vertex, hit.second);
      }
    }
    if (vertex != kNoIndex) {
      rep.report(rep.hole_line(h), [&] {
        return "hole " + rep.id(h) + ": seed " + coords(seed) + " is " + rep.vertex_with_line(vertex) +
               ", on the boundary of every region there: which one it removes is undefined; move it inside the "
               "region to remove";
      });
      continue;
    }
    Index on = kNoIndex;
    const auto consider = [&](Index s) {
      clock.tick();
      const Segment& sg = g.segments[s];
      if (in_segment_interior(g.points[sg.a], g.points[sg.b], seed)) on = std::min(on, s);
    };
    if (scan) {
      for (Index s = 0; s < g.segments.size() && on == kNoIndex; ++s) {
        if (!proper[s]) continue;
        const Point2& a = g.points[g.segments[s].a];
        const Point2& b = g.points[g.segments[s].b];
        if (seed.x < std::min(a.x, b.x) || seed.x > std::max(a.x, b.x) || seed.y < std::min(a.y, b.y) ||
            seed.y > std::max(a.y, b.y)) {
          continue;
        }
        consider(s);
      }
    } else {
      hits.clear();
      segments->query(bgi::intersects(BPoint(seed.x, seed.y)), std::back_inserter(hits));
      for (const auto& hit : hits) consider(hit.second);
    }
    if (on != kNoIndex) {
      rep.report(rep.hole_line(h), [&] {
        return "hole " + rep.id(h) + ": seed " + coords(seed) + " lies on " + rep.segment(on, true) +
               ": which side it removes is undefined; move it inside the region to remove";
      });
    }
  }
}

}  // namespace

Diagnostics validate_pslg(const Pslg& g, const SourceMap& where, const Deadline& deadline) {
  Diagnostics out;
  DeadlineCheck clock(deadline);
  Reporter rep(g, where, out);
  check_arrays(g, rep);
  const std::vector<char> usable = check_finite(g, rep);
  std::vector<char> proper = check_segment_ends(g, usable, rep);
  check_duplicate_points(g, usable, rep);
  check_duplicate_segments(g, proper, rep);
  check_segment_pairs(g, proper, rep, clock);
  check_points_on_segments(g, usable, proper, rep, clock);
  check_hole_seeds(g, usable, proper, rep, clock);
  return out;
}

}  // namespace drlab::kernel
