// Issue #22 req 1: the replay's own triangulation of the committed points (verify/events/
// event_replay.cpp). A CGAL Constrained_Delaunay_triangulation_2 with exact predicates
// (Epick, No_constraint_intersection_requiring_constructions_tag: no construction is ever made, a crossing of constraints is an
// error) whose constraints are the current subsegments, kept step by step as the log commits
// points and splits subsegments -- the thesis's mesh (§2.3: "the Delaunay triangulation of the
// committed points", with the current segments beside it; §6.2 and Chew: a constrained
// Delaunay triangulation throughout). Nothing of engine/ is used: CGAL is the second opinion's
// structure, verify/exact.h decides every extra predicate.
//
// Each face knows whether it lies in the domain Ω (Triangle's -p semantics, as
// verify/mesh/input_domain.h: the region reachable from infinity without crossing a segment
// and the regions of hole seeds are outside). A face made by an insertion or a split learns it
// from a face of its region that survived (regions are bounded by constraints and only the
// split chain moves), or from the side of the split chain it is on.
//
// The CGAL types stay in replay_triangulation.cpp (its own library, drlab_verify_cgal, so that
// CGAL's compile options reach that file only).
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/pslg.h"

namespace drlab::verify {

class ReplayTriangulation {
 public:
  ReplayTriangulation();
  ~ReplayTriangulation();
  ReplayTriangulation(const ReplayTriangulation&) = delete;
  ReplayTriangulation& operator=(const ReplayTriangulation&) = delete;

  // The input points (ids 0 .. n-1), the input segments as constraints, the hole seeds.
  // False (and `error()` says why) when CGAL refuses: crossing segments.
  bool build(const std::vector<Point2>& points, const std::vector<std::pair<Index, Index>>& segments,
             const std::vector<Point2>& holes);
  // Commits point `id` (the next id) off every constraint: a circumcenter.
  // `near`: a committed id whose star starts the point location (kNoIndex: CGAL's default).
  bool insert(Index id, const Point2& p, Index near = kNoIndex);
  // Splits the constrained edge (a, b) at the new point `id`: (a, id) and (id, b) become the
  // constraints in its place (the point may lie a rounding off the line ab).
  bool split(Index a, Index b, Index id, const Point2& p);
  [[nodiscard]] bool ok() const;
  [[nodiscard]] const std::string& error() const;

  // Where a point lies now.
  enum class Where { Face, Edge, ConstrainedEdge, Vertex, OutsideHull };
  struct Location {
    Where where = Where::OutsideHull;
    int in_domain = -1;  // 1 in Ω, 0 not, -1 unknown; for a constrained edge: 1 if either side is
    int both_in = -1;    // for a constrained edge: both sides in Ω (1), or not (0)
  };
  // `near`: a committed id whose star starts the walk (kNoIndex: CGAL's default start).
  [[nodiscard]] Location locate(const Point2& p, Index near = kNoIndex) const;

  // Is triangle (a, b, c) (committed ids, not collinear) a triangle of some constrained
  // Delaunay triangulation of the committed points and current subsegments? Face: it is a
  // face of this one. Tie: it is not, but every face meeting its interior has its
  // circumcircle (cocircular points: another triangulation has it) and no constraint meets its
  // interior. Absent: neither. Undecided: the tie search exceeded its budget.
  enum class Presence { Face, Tie, Absent, Undecided };
  struct Present {
    Presence presence = Presence::Absent;
    int in_domain = -1;  // of the face(s) it is, when Face or Tie
    std::string why;     // Absent: in words
  };
  [[nodiscard]] Present present(Index a, Index b, Index c) const;

  // Every finite face in Ω: its corners (counter-clockwise) and whether a neighbour across an
  // unconstrained edge is cocircular with it (the triangulation is not unique there).
  void for_each_domain_face(const std::function<void(const Index (&)[3], bool tied)>& f) const;
  // Every constrained edge (a, b) with the apices of its two faces (kNoIndex for the infinite
  // side).
  void for_each_constrained_edge(const std::function<void(Index a, Index b, Index apex1, Index apex2)>& f) const;
  [[nodiscard]] std::size_t faces_with_unknown_domain() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace drlab::verify
