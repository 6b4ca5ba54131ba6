// How a refinement engine runs: the input triangulated (setup_refinement), Chapter IV's
// augmenting points or Chew's pre-split placed, then the one loop of engine/refine/refiner.h
// with the engine's four policies, and the report every refinement engine writes. An engine
// of the registry (engine/engines/registry.cpp) is run_refined<Split, Quality, Steiner,
// Encroach>; this header is included only there.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <type_traits>

#include "engine/engines/augment.h"
#include "engine/engines/refinement.h"
#include "engine/engines/registry.h"
#include "engine/kernel/constructions.h"
#include "engine/kernel/uniform.h"
#include "engine/policies/quality.h"
#include "engine/policies/quality_chew.h"
#include "engine/refine/events.h"
#include "engine/refine/observer.h"
#include "engine/refine/refiner.h"

namespace drlab::engines::detail {

using state::RefineState;
using state::VertexKind;


inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

inline refine::BadOrder parse_order(const std::string& s) {
  if (const auto o = parse_name(refine::kBadOrderNames, s)) return *o;
  throw std::invalid_argument("unknown --order '" + s + "' (" + name_list(refine::kBadOrderNames) + ")");
}

// Chapter IV augmentation before refinement: split each input segment at its planned
// augmenting points, then make the pieces the input the loop refines (§5.7: the augmented
// input is "fed to" the algorithm). Pieces keep the index of their original segment.
// A planned point that cannot be placed at its rounded coordinates (it rounds onto a vertex,
// or beyond another segment: two segments meeting at an angle the doubles cannot resolve,
// issue 26) ends the run at the precision floor before the loop, as chew's pre-split does:
// the input is valid, the coordinates are what fail.
template <class Sink>
std::optional<refine::Stop> augment(RefinementSetup& s, const std::vector<AugmentPoint>& plan,
                                    refine::RunObserver<Sink>& obs, std::uint64_t& step, std::size_t& added) {
  added = 0;
  if (plan.empty()) return std::nullopt;
  std::vector<state::InputSegment> pieces;
  for (std::size_t i = 0; i < s.state.input_segments.size(); ++i) {
    const state::InputSegment in = s.state.input_segments[i];
    const Point2 a = s.tri.point(in.a);
    std::vector<std::pair<double, Point2>> cuts;  // distance from a, point
    const double len = kernel::distance(a, s.tri.point(in.b));
    for (const AugmentPoint& ap : plan) {
      if (ap.input_segment != static_cast<int>(i)) continue;
      cuts.emplace_back(ap.from == in.a ? ap.distance : len - ap.distance, ap.p);
    }
    std::sort(cuts.begin(), cuts.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    Index prev = in.a;
    for (const auto& [d, p] : cuts) {
      (void)d;
      const mesh::InsertResult r = s.tri.split_edge(prev, in.b, p);
      if (!r.inserted) {
        const double len_here = kernel::distance(s.tri.point(prev), s.tri.point(in.b));
        return refine::Stop{RunStatus::PrecisionFloor,
                            "the augmenter's point on input segment " + std::to_string(i) +
                                " cannot be placed at its rounded coordinates" +
                                (r.vertex != kNoIndex ? " (it rounds onto vertex " + std::to_string(r.vertex) + ")"
                                                      : std::string(" (it would cross another segment)")),
                            {"split", len_here}};
      }
      ++step;
      ++added;
      s.state.set_vertex(r.vertex, VertexKind::Augment, static_cast<int>(i));
      obs.preprocessing_split(step, r.vertex, s.tri.point(r.vertex), VertexKind::Augment, static_cast<int>(i), prev,
                              in.b, 0.5 * kernel::distance(s.tri.point(prev), s.tri.point(in.b)),
                              refine::SplitCause::Augment);
      pieces.push_back({prev, r.vertex, in.marker, static_cast<int>(i)});
      prev = r.vertex;
    }
    pieces.push_back({prev, in.b, in.marker, static_cast<int>(i)});
  }
  s.state.input_segments = pieces;
  s.state.start_from_input_segments();
  return std::nullopt;
}

// Chew's pre-split (§1.2; Chew 1989): every segment cut into n equal pieces of length in
// [h, √3 h], before the loop, which never splits a segment again. The piece counts are
// decided exactly (kernel::uniform_pieces: n is the smallest with L/n <= √3 h) and the points
// are the correctly rounded points at i/n of their input segment (state.point_on_input).
//
// h. Given (--h > 0): used as given. Otherwise the default rule (kernel::largest_uniform_h):
// the largest h no longer than the shortest segment for which EVERY segment allows pieces in
// [h, √3 h] — a segment of length L does iff h <= L/2 or L/√3 <= h <= L (the gap (L/2, L/√3)
// is where one piece is too long and two too short). The shortest segment itself is that h
// unless some segment's length lies in (√3 L_min, 2 L_min); then h drops to a smaller
// candidate (some L_i / 2, at worst L_min / 2). Candidates are rounded down to doubles and
// tested exactly.
//
// A given h that some segment does not allow (L < h, or L in (√3 h, 2 h)): that segment
// gets the fallback n = the smallest count with pieces <= √3 h (the bound Chew's lemma on
// circumcenters needs; engine/policies/encroachment_chew.h), its pieces shorter than h; the
// number of such segments is run.json's engine_report.chew.segments_outside_range.
struct ChewPlan {
  double h = 0;
  bool default_h = false;
  double shortest_segment = 0;
  std::vector<kernel::UniformPieces> pieces;  // per current subsegment, in order
  std::uint64_t points = 0;                   // Σ (n − 1), saturating at 2^63
  bool saturated = false;
  std::size_t outside_range = 0;
};

inline ChewPlan plan_chew_presplit(const RefinementSetup& s, double h_option) {
  ChewPlan plan;
  std::vector<CGAL::Gmpq> lengths;
  for (const state::Subsegment& sub : s.state.subsegments) {
    lengths.push_back(kernel::squared_distance_exact(s.tri.point(sub.a), s.tri.point(sub.b)));
  }
  if (!lengths.empty()) {
    plan.shortest_segment = kernel::sqrt_down(*std::min_element(lengths.begin(), lengths.end()));
  }
  plan.default_h = !(h_option > 0);
  plan.h = plan.default_h ? kernel::largest_uniform_h(lengths) : h_option;
  if (!(plan.h > 0)) return plan;  // no segments: nothing to pre-split, and no size
  constexpr std::uint64_t kCap = std::uint64_t{1} << 63;
  for (const CGAL::Gmpq& l2 : lengths) {
    const kernel::UniformPieces p = kernel::uniform_pieces(l2, plan.h);
    plan.pieces.push_back(p);
    if (!p.within) ++plan.outside_range;
    if (p.saturated || plan.points > kCap - p.n) {
      plan.saturated = true;
      plan.points = kCap;
    } else if (!plan.saturated) {
      plan.points += p.n - 1;
    }
  }
  return plan;
}

// Places the planned points. The time limit is checked every 256 points; returns the stop
// (budget-exhausted on time, precision-floor when a rounded point cannot be placed) or none.
template <class Sink>
std::optional<refine::Stop> chew_presplit(RefinementSetup& s, const ChewPlan& plan, refine::RunObserver<Sink>& obs,
                                          std::uint64_t& step, std::chrono::steady_clock::time_point t0,
                                          double time_limit_s, std::uint64_t& placed) {
  const std::size_t count = s.state.subsegments.size();
  for (std::uint32_t k = 0; k < count; ++k) {
    const state::Subsegment sub = s.state.subsegments[k];
    const std::uint64_t n = plan.pieces[k].n;
    Index prev = sub.a;
    std::uint32_t cur = k;
    for (std::uint64_t i = 1; i < n; ++i) {
      if (interrupt_requested()) {
        return refine::Stop{RunStatus::Interrupted, "interrupted by signal " + std::to_string(interrupt_signal()) +
                                                        " during chew's pre-split, after " + std::to_string(placed) +
                                                        " of " + std::to_string(plan.points) + " points"};
      }
      if ((placed & 255) == 0 && seconds_since(t0) > time_limit_s) {
        return refine::Stop{RunStatus::BudgetExhausted,
                            "time limit of " + std::to_string(time_limit_s) + " s reached during chew's pre-split, after " +
                                std::to_string(placed) + " of " + std::to_string(plan.points) + " points"};
      }
      // The point at i/n of the segment, exactly, rounded once (kernel::point_on_segment).
      const kernel::SegmentParam t =
          s.state.param(sub.t0) + (s.state.param(sub.t1) - s.state.param(sub.t0)) *
                                                            kernel::SegmentParam(static_cast<long>(i), static_cast<long>(n));
      const Point2 p = s.state.point_on_input(sub.input_segment, t);
      const state::Subsegment piece = s.state.subsegments[cur];
      const mesh::InsertResult r = s.tri.split_edge(prev, piece.b, p);
      if (!r.inserted) {
        const double len = kernel::distance(s.tri.point(prev), s.tri.point(piece.b));
        return refine::Stop{RunStatus::PrecisionFloor,
                            "chew's pre-split point " + std::to_string(i) + "/" + std::to_string(n) + " of segment " +
                                std::to_string(sub.input_segment) + " cannot be placed at its rounded coordinates",
                            {"split", len}};
      }
      ++step;
      ++placed;
      s.state.set_vertex(r.vertex, VertexKind::Presplit, piece.input_segment, piece.imaginary_segment);
      cur = s.state.split_subsegment(cur, r.vertex, 2, false, t).second;
      obs.preprocessing_split(step, r.vertex, s.tri.point(r.vertex), VertexKind::Presplit, piece.input_segment, prev,
                              piece.b, 0.5 * kernel::distance(s.tri.point(prev), s.tri.point(piece.b)),
                              refine::SplitCause::Presplit);
      prev = r.vertex;
    }
  }
  return std::nullopt;
}

// Chew's hypotheses on the triangulation the loop starts from (encroachment_chew.h): every
// pre-split piece in [h, √3 h] — as planned, in exact parameters: the rounding of its ends
// may bring a piece of exactly h (the default h is a right end of an allowed interval) an
// ulp below h, so pieces are not re-measured — and every other edge of the domain at least
// h long, decided exactly (the nearest visible neighbour of a vertex is a neighbour in the
// constrained Delaunay triangulation, so this is "no two vertices that see each other are
// closer than h"). There is no exemption for corners: at an input angle below 60° the first
// two pre-split points may be closer than h, and the corpus shows what follows — angles down
// to 26° at θ* ≈ 32° and circumcenters beyond segments — so such an input does not meet
// the hypotheses and run.json claims no guarantee for it.
inline bool chew_hypotheses_hold(const mesh::Triangulation& tri, const ChewPlan& plan) {
  if (plan.outside_range > 0) return false;
  const CGAL::Gmpq h2 = CGAL::Gmpq(plan.h) * CGAL::Gmpq(plan.h);
  for (mesh::TriId t = 0; t < tri.tri_slots(); ++t) {
    const mesh::Tri& tr = tri.tri(t);
    if (tr.is_ghost() || tr.outside) continue;
    for (int i = 0; i < 3; ++i) {
      if (tr.is_constrained(i)) continue;  // a pre-split piece, in range by the plan
      const Index a = tr.v[mesh::next3(i)], b = tr.v[mesh::prev3(i)];
      if (kernel::squared_distance_exact(tri.point(a), tri.point(b)) < h2) return false;
    }
  }
  return true;
}

template <class Split, class Quality, class Steiner, class Encroach, class Sink>
EngineRun refine_with(const Pslg& input, const EngineOptions& o, Split split, Quality quality, Steiner steiner,
                      Encroach encroach, Sink& sink) {
  refine::RunObserver<Sink> obs(sink);
  EngineRun run;
  const auto t0 = std::chrono::steady_clock::now();
  RefinementSetup s = setup_refinement(input, o.prebuilt_cdt);
  s.state.points = &s.tri.points();
  // Steps 0 .. n-1 are the input points; `step` is always the last step used.
  std::uint64_t step = input.points.empty() ? 0 : input.points.size() - 1;
  for (Index v = 0; v < input.points.size(); ++v) obs.input_point(v, v, input.points[v]);
  std::size_t augmented = 0;
  std::optional<refine::Stop> early = augment(s, plan_augmentation(input, o.augment, o.augment_unit), obs, step, augmented);
  // A policy that measures input angles reads the mesh's vertices: with an augmenter, the
  // endpoints of the (augmented) input segments include the augmenting points.
  if constexpr (requires { quality.points; }) quality.points = &s.tri.points();
  double h = o.h;
  constexpr bool kChew = std::is_same_v<Quality, policies::ChewQuality>;
  ChewPlan chew;
  std::uint64_t presplit_placed = 0;
  bool chew_hypotheses = false;
  // `early`: the augmenter or a pre-split ended the run before the loop.
  if constexpr (kChew) {
    if (!early) chew = plan_chew_presplit(s, o.h);
    h = chew.h;
    quality.h = h;
    if (early) {
      // The augmenter stopped the run: nothing is pre-split.
    } else if (chew.saturated || chew.points > o.max_steiner) {
      // Bounded before any point is placed: the count is known exactly from the plan.
      early = refine::Stop{RunStatus::BudgetExhausted,
                           "chew's pre-split needs " + (chew.saturated ? std::string("more than 2^62") : std::to_string(chew.points)) +
                               " points at h = " + std::to_string(h) + ", more than the Steiner point limit of " +
                               std::to_string(o.max_steiner) + "; none placed"};
    } else {
      early = chew_presplit(s, chew, obs, step, t0, o.time_limit_s, presplit_placed);
    }
    if (!early) chew_hypotheses = chew_hypotheses_hold(s.tri, chew);
  }
  const double t_setup = seconds_since(t0);
  refine::RefineOptions ro;
  ro.max_steiner = o.max_steiner;
  ro.time_limit_s = o.time_limit_s;
  if constexpr (kChew) {
    // --max-steiner and --time-limit bound the pre-split and the loop together.
    ro.max_steiner = o.max_steiner - presplit_placed;
    ro.time_limit_s = std::max(0.0, o.time_limit_s - t_setup);
  }
  ro.order = parse_order(o.order);
  ro.split_all_encroached = !o.split_one_encroached;
  ro.queue_compaction_from = o.queue_compaction_from;
  if (o.progress != nullptr) {
    ro.progress_interval_s = o.progress_interval_s;
    ro.progress = [&o](const refine::RefineProgress& p) {
      char line[256];
      std::snprintf(line, sizeof line,
                    "%s: %.0f s, step %llu, %zu vertices, %zu splits and %zu triangles queued, shortest subsegment %.3g\n",
                    std::string(engine_row(o.engine).name).c_str(), p.elapsed_s, static_cast<unsigned long long>(p.steps), p.vertices,
                    p.queued_splits, p.queued_triangles, p.shortest_subsegment);
      *o.progress << line << std::flush;
    };
  }
  const auto t1 = std::chrono::steady_clock::now();
  refine::Refiner<Split, Quality, Steiner, Encroach, Sink> refiner(s.tri, s.state, split, quality, steiner, encroach,
                                                                   obs, ro);
  refine::RefineStatus status;
  if (early) {
    status = {early->status, std::move(early->detail), step, early->floor};
  } else {
    status = refiner.run(step);
  }
  const double t_refine = seconds_since(t1);
  run.status = status.status;
  // What only the loop needed goes before the output is built beside the triangulation, and
  // the output takes the triangulation's points rather than a copy (the triangulation is not
  // used after this): the run's peak memory is near here.
  refiner.release_work();
  s.state.release_current_segments();
  run.mesh = s.tri.release_to_mesh(o.whole_hull);
  s.state.points = nullptr;
  run.mesh.has_segment_markers = true;
  run.mesh.first_index = input.first_index;
  // Counts by kind and the angle range over the domain's triangles.
  std::size_t kinds[std::size(state::kVertexKindNames)] = {};
  run.vertex_kinds.reserve(s.state.vertices.size());
  for (const auto& vi : s.state.vertices) {
    ++kinds[static_cast<std::size_t>(vi.kind)];
    run.vertex_kinds.push_back(state::to_string(vi.kind));
  }
  // The running extremes are compared by filtered cosines (kernel::compare_angle) and an
  // angle's atan2 value is computed only when it may beat one, which gives the values a
  // full atan2 scan would.
  kernel::AngleBound min_angle(kernel::kPi), max_angle(0);
  for (const auto& t : run.mesh.triangles) {
    const Point2 q[3] = {run.mesh.points[t.v[0]], run.mesh.points[t.v[1]], run.mesh.points[t.v[2]]};
    for (int i = 0; i < 3; ++i) {
      const Point2 &a = q[i], &b = q[(i + 1) % 3], &c = q[(i + 2) % 3];
      if (kernel::compare_angle(a, b, c, min_angle) < 0) min_angle = kernel::AngleBound(kernel::angle_at(a, b, c));
      if (kernel::compare_angle(a, b, c, max_angle) > 0) max_angle = kernel::AngleBound(kernel::angle_at(a, b, c));
    }
  }
  nlohmann::json counts = nlohmann::json::object();
  for (const auto& row : state::kVertexKindNames) counts[std::string(row.name)] = kinds[static_cast<std::size_t>(row.value)];
  run.report["status_detail"] = status.detail;
  if (status.status == RunStatus::PrecisionFloor) {
    // The floor as numbers, beside the input's size: a true floor has a length within a few
    // units in the last place of the coordinates, far below the bounding box's diagonal.
    double lo_x = HUGE_VAL, lo_y = HUGE_VAL, hi_x = -HUGE_VAL, hi_y = -HUGE_VAL;
    for (const Point2& q : input.points) {
      lo_x = std::min(lo_x, q.x), hi_x = std::max(hi_x, q.x), lo_y = std::min(lo_y, q.y), hi_y = std::max(hi_y, q.y);
    }
    nlohmann::json f = {{"what", std::string(status.floor.what)},
                        {"length", status.floor.length},
                        {"bbox_diagonal", input.points.empty() ? 0.0 : std::hypot(hi_x - lo_x, hi_y - lo_y)}};
    if (status.floor.what == "split") f["subsegment_length"] = status.floor.length;
    if (status.floor.nearest_distance >= 0) f["nearest_distance"] = status.floor.nearest_distance;
    run.report["precision_floor"] = f;
  }
  run.report["counts_by_kind"] = counts;
  run.report["steiner_points"] = s.state.vertices.size() - input.points.size();
  run.report["augment"] = {{"augmenter", to_string(o.augment)},
                           {"points", augmented},
                           {"augmented_segments", s.state.input_segments.size()}};
  run.report["rejected_circumcenters"] = refiner.rejected_count();
  run.report["steps"] = status.steps;
  run.report["angles_deg"] = {{"min", run.mesh.triangles.empty() ? 0.0 : kernel::degrees(min_angle.radians)},
                              {"max", run.mesh.triangles.empty() ? 0.0 : kernel::degrees(max_angle.radians)}};
  run.report["policies"] = {{"split", Split::kName}, {"quality", Quality::kName}, {"encroachment", Encroach::kName}};
  if constexpr (requires { encroach.disc; }) run.report["diametral_disc"] = name_of(kernel::kDiametralDiscNames, encroach.disc);
  if constexpr (Sink::kEnabled) run.report["event_schema"] = refine::kEventSchema;
  if constexpr (kChew) {
    run.report["h"] = h;
    // Domain triangles of the output whose circumradius still exceeds h (exact): 0 unless a
    // circumcenter was hidden from its triangle or a budget ended the run.
    std::size_t above_h = 0;
    for (const auto& t : run.mesh.triangles) {
      if (kernel::compare_circumradius(run.mesh.points[t.v[0]], run.mesh.points[t.v[1]], run.mesh.points[t.v[2]], h) ==
          kernel::Sign::Positive) {
        ++above_h;
      }
    }
    nlohmann::json rejected = nlohmann::json::object();
    for (const auto& row : refine::kRejectReasonNames) {
      if (row.value != refine::RejectReason::None) rejected[std::string(row.name)] = refiner.rejected_count(row.value);
    }
    run.report["chew"] = {{"h", h},
                          {"h_rule", chew.default_h ? "default" : "given"},
                          {"shortest_segment", chew.shortest_segment},
                          {"presplit_points", presplit_placed},
                          {"presplit_planned", chew.saturated ? nlohmann::json(nullptr) : nlohmann::json(chew.points)},
                          {"segments_outside_range", chew.outside_range},
                          {"hypotheses_hold", chew_hypotheses},
                          {"hidden_committed", refiner.hidden_committed_count()},
                          {"rejected", rejected},
                          {"triangles_above_h", above_h}};
    if (status.status == RunStatus::Ok && above_h > 0) {
      run.report["status_detail"] = std::to_string(above_h) +
                                    " triangles keep a circumradius above h: their circumcenters lay beyond a segment "
                                    "(Chew's hypotheses fail on this input; engine_report.chew)";
    }
  }
  run.report["timings_s"] = {{"setup", t_setup}, {"refine", t_refine}};
  run.report["diagnostics"] = obs.shrink().diagnostics(s.state);
  return run;
}


// A policy with parameters is built by its static from(params); one without, by default.
template <class Policy>
Policy make_policy(const policies::PolicyParams& p) {
  if constexpr (requires { Policy::from(p); }) {
    return Policy::from(p);
  } else {
    return Policy{};
  }
}

}  // namespace drlab::engines::detail

namespace drlab::engines {

// One refinement engine: the loop with these four policies, the event log written when
// options.events is set (JsonlSink) and compiled away otherwise (NullSink).
template <class Split, class Quality, class Steiner, class Encroach>
EngineRun run_refined(const Pslg& input, const EngineOptions& o) {
  const policies::PolicyParams params{kernel::AngleBound(kernel::radians(o.min_angle_deg)),
                                      policies::SizeBounds{o.max_area, o.max_edge}, o.h, o.disc, o.shell_unit};
  const auto split = detail::make_policy<Split>(params);
  const auto quality = detail::make_policy<Quality>(params);
  const auto steiner = detail::make_policy<Steiner>(params);
  const auto encroach = detail::make_policy<Encroach>(params);
  if (o.events != nullptr) {
    refine::JsonlSink sink(*o.events);
    return detail::refine_with(input, o, split, quality, steiner, encroach, sink);
  }
  refine::NullSink sink;
  return detail::refine_with(input, o, split, quality, steiner, encroach, sink);
}

}  // namespace drlab::engines
