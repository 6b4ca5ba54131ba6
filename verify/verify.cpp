#include "verify/verify.h"

#include <chrono>
#include <future>
#include <memory>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "verify/mesh/angle_bound.h"
#include "verify/events/event_checks.h"
#include "verify/events/event_log.h"
#include "verify/events/event_replay.h"
#include "verify/theorems/theorems.h"
#include "verify/theorems/augmentation.h"
#include "verify/mesh/verifier.h"
#include "verify/registry.h"

namespace drlab::verify {

namespace basic {

namespace {

// A mesh check's verdict from its parts: holds when it passed; FAILS when a part counted a
// defect; undecided when the only parts that did not pass are ones that could not be decided.
void settle_from_parts(CheckResult& c) {
  if (c.verdict) return;
  if (c.passed) {
    c.verdict = Verdict::Holds;
    return;
  }
  bool defect = false, undecidable = false;
  if (c.details.is_object() && c.details.contains("parts") && c.details.at("parts").is_array()) {
    for (const Json& p : c.details.at("parts")) {
      if (p.value("passed", true)) continue;
      if (p.value("count", 0) > 0) defect = true;
      else undecidable = true;
    }
  } else {
    defect = true;
  }
  c.verdict = defect || !undecidable ? Verdict::Fails : Verdict::Undecided;
}

// An n/a or measured result's hypothesis, named as its registry row names it (the row's
// hypothesis whose requirement the result's opens with), and for an assumption on the input
// where it fails, with the classification's witness.
void complete_unmet(CheckResult& c, const InputAssumptions& assumptions) {
  if (c.verdict != Verdict::NotApplicable && c.verdict != Verdict::Measured) return;
  Unmet& u = c.unmet;
  if (const CheckRow* row = find_check(c.name)) {
    std::size_t best = 0;
    for (const Hypothesis& h : row->hypotheses) {
      if (u.requires_.rfind(h.requires_, 0) == 0 && h.requires_.size() > best) {
        best = h.requires_.size();
        u.hypothesis = h.name;
      }
    }
    // A requirement the check decided itself, "maximal (the boundary turns right at vertex 4)":
    // what follows the row's requirement says where.
    if (best > 0 && u.where.empty() && best < u.requires_.size()) {
      std::string rest = u.requires_.substr(best);
      while (!rest.empty() && (rest.front() == ' ' || rest.front() == ':' || rest.front() == ',')) rest.erase(0, 1);
      if (rest.size() >= 2 && rest.front() == '(' && rest.back() == ')') rest = rest.substr(1, rest.size() - 2);
      u.where = rest;
    }
  }
  if (u.where.empty() && u.requires_.rfind("Assumption ", 0) == 0 &&
      u.requires_.find(" of the ") == std::string::npos && u.requires_.find(" or ") == std::string::npos) {
    const nlohmann::json& a = assumptions.get();
    const Unmet w = unmet_requirement(u.requires_, &a, u.hypothesis);
    u.where = w.where;
    u.witness = w.witness;
  }
  if (u.where.empty() && u.requires_.rfind("kappa-hat <=", 0) == 0 && c.details.contains("kappa_hat_deg")) {
    u.where = "kappa-hat = " + c.details.at("kappa_hat_deg").dump() + " degrees";
  }
}

}  // namespace

// =========================================================================================

Report Verifier::run(std::future<InputDomain> domain) {
  if (!std::isfinite(opt_.segment_ulps) || opt_.segment_ulps < 0) {
    throw std::invalid_argument("segment_ulps must be a finite number >= 0");
  }
  if (!std::isfinite(opt_.segment_tol) || opt_.segment_tol < 0) {
    throw std::invalid_argument("segment_tol must be a finite number >= 0");
  }
  // Unknown theorem names and bad angle bounds throw std::invalid_argument before any work.
  const std::vector<const TheoremCheck*> theorems = select_theorems(opt_.theorems);
  const std::vector<const EventCheck*> event_theorems = select_event_checks(opt_.theorems);
  if (!event_theorems.empty() && opt_.events == nullptr) {
    throw std::invalid_argument("the per-event checks (--theorems events, " + std::string(event_theorems[0]->name) +
                                ", ...) need the run's event log (--events DIR/events.jsonl)");
  }
  if (!known_augmenter(opt_.augmenter)) {
    throw std::invalid_argument("unknown augmenter '" + opt_.augmenter + "' (bra, bra-all, fsa, fsa-all)");
  }
  // AngleBound validates the bounds (throws std::invalid_argument): fail before any work.
  for (const auto& bound : {opt_.min_angle_deg, opt_.max_angle_deg}) {
    if (bound) {
      [[maybe_unused]] const AngleBound check(*bound);
    }
  }

  // With theorem checks on more than one thread, the input's assumptions (a function of the
  // input alone, which several checks read) are classified on a second thread while the basic
  // checks run; a check that asks first waits for it (InputAssumptions::get is call_once). An
  // exception there leaves the flag unset, so the check that asks computes (and throws) again.
  const InputAssumptions assumptions(in_);
  const unsigned threads = opt_.threads == 0 ? std::thread::hardware_concurrency() : opt_.threads;
  std::jthread prefetch;
  if ((!theorems.empty() || !event_theorems.empty()) && threads >= 2) {
    prefetch = std::jthread([&assumptions] {
      try {
        (void)assumptions.get();
      } catch (...) {
      }
    });
  }

  // Wall-clock seconds per phase, reported in the setup (what a 10^6-triangle run
  // spends where). Each phase is timed on the thread that runs it; with two threads or more
  // the phases of one stage below overlap, so their sum exceeds the elapsed time.
  json timings = json::object();
  auto clock = start_;
  const auto lap = [&](const char* phase) {
    const auto now = std::chrono::steady_clock::now();
    timings[phase] = std::chrono::duration<double>(now - clock).count();
    clock = now;
  };
  const auto timed = [](double& seconds, auto&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  lap("mesh_topology");
  // verify_mesh started the input's domain on another thread while topo_ was built (the two
  // largest parts of the preparation, and independent: one reads the input, one the mesh).
  dom_ = domain.valid() ? domain.get() : build_input_domain(in_);
  lap("input_domain");
  // What the input does not define, the verifier does not judge (README "The contract"): a
  // hole seed on a segment or an input point removes an undefined side, and an empty domain
  // has nothing to cover. Both are input errors (drlab verify exits 2), as they are for
  // drlab mesh, decided here from the input alone.
  for (std::size_t h = 0; h < dom_.hole_face.size(); ++h) {
    if (dom_.hole_face[h] == InputDomain::kOnSegment) {
      throw std::invalid_argument("hole " + std::to_string(static_cast<long long>(h) + in_.first_index) +
                                  " of the input lies on a segment or an input point: which side it removes is "
                                  "undefined");
    }
  }
  if (dom_.domain_area2.sign() == 0) {
    throw std::invalid_argument("the input's domain is empty (its area, computed from the input, is 0): there is "
                                "nothing for a mesh to cover");
  }
  // The basic checks in three stages, each of two independent halves: with two threads or
  // more (Options::threads) the second half of a stage runs on another thread while this one
  // runs the first. What each half writes only that half reads within the stage (verifier.h):
  //   1. orientations and the area sum  |  the vertex index and the point grids
  //   2. complex_local (orientations, grid, index)  |  conformality (index, domain), angles
  //   3. delaunay (chains, orientations, grid)  |  holes, complex_finish (chains, complex parts)
  // The report is the same for every thread count; only the timings differ.
  const bool parallel = basic_threads_ >= 2;
  const auto stage = [parallel](auto&& first, auto&& second) {
    if (!parallel) {
      first();
      second();
      return;
    }
    std::future<void> other = std::async(std::launch::async, second);
    try {
      first();
    } catch (...) {
      other.wait();  // the other half reads what this frame owns: never leave it running
      throw;
    }
    other.get();
  };
  double t_orient = 0, t_index = 0, t_complex_local = 0, t_conformality = 0, t_delaunay = 0, t_angles = 0,
         t_holes = 0, t_complex_finish = 0;
  CheckResult conf, del, ang, hol, cpx;
  stage([&] { timed(t_orient, [&] { compute_orientations(); }); },
        [&] { timed(t_index, [&] { index_vertices(); build_grid(); }); });
  stage([&] { timed(t_complex_local, [&] { complex_local(); }); },
        [&] {
          timed(t_conformality, [&] { conf = conformality(); });
          timed(t_angles, [&] { ang = angles(); });
        });
  stage([&] { timed(t_delaunay, [&] { del = delaunay(); }); },
        [&] {
          timed(t_holes, [&] { hol = holes(); });
          timed(t_complex_finish, [&] { cpx = complex_finish(); });
        });
  timings["preparation"] = t_orient + t_index;
  timings["complex_local"] = t_complex_local;
  timings["conformality"] = t_conformality;
  timings["delaunay"] = t_delaunay;
  timings["angles"] = t_angles;
  timings["holes"] = t_holes;
  timings["complex_coverage"] = t_complex_finish;
  timings["basic_checks_elapsed"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock).count();
  clock = std::chrono::steady_clock::now();

  Report report;
  report.checks = {std::move(cpx), std::move(del), std::move(conf), std::move(ang), std::move(hol)};
  for (CheckResult& c : report.checks) settle_from_parts(c);
  json input_assumptions = nullptr;  // with theorem checks: the input's classification
  std::unique_ptr<LfsIndex> lfs_index;
  if (!theorems.empty() || !event_theorems.empty()) {
    lfs_index = std::make_unique<LfsIndex>(in_);
    lap("lfs_index");
  }
  if (!theorems.empty()) {
    const LfsIndex& lfs = *lfs_index;
    std::vector<Index> on_segment(P_.size(), kNoIndex);
    for (std::size_t s = 0; s < chain_.size(); ++s) {
      for (std::size_t i = 1; i + 1 < chain_[s].size(); ++i) on_segment[chain_[s][i]] = static_cast<Index>(s);
    }
    IntegralOptions io;
    io.gap = opt_.integral_gap;
    io.deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                          std::chrono::duration<double>(opt_.integral_seconds));
    IntegralCache integrals(in_, lfs, io);
    integrals.set_to_gap(opt_.integral_to_gap);
    const TheoremInput ti{in_, mesh_, report, opt_, lfs, on_segment, integrals, &assumptions};
    auto results = run_theorem_checks(theorems, ti, opt_.threads);
    for (std::size_t i = 0; i < results.size(); ++i) {
      timings[std::string(theorems[i]->name)] = results[i].second;
      report.checks.push_back(std::move(results[i].first));
    }
    // The hypotheses about the input that the checks read, in the report (drlab info has the
    // witnesses): theta*, the largest degree, each assumption and the theorems they open.
    const nlohmann::json& a = assumptions.get();
    json held = json::object();
    for (const auto& x : a.at("assumptions")) held[x.at("name").get<std::string>()] = x.at("holds");
    json opened = json::object();
    for (const auto& t : a.at("theorems")) opened[t.at("name").get<std::string>()] = t.at("input_hypotheses_hold");
    input_assumptions = json{{"theta_star_deg", a.at("theta_star_deg")},
                             {"max_degree", a.at("max_degree").at("degree")},
                             {"assumptions_hold", held},
                             {"theorems_input_hypotheses_hold", opened},
                             {"witnesses", "drlab info INPUT (its \"assumptions\" block)"}};
    lap("theorem_checks");
  }
  // Issue #12: the event log, replayed with the verifier's own structures, then the per-event
  // checks on the replay (verify/events/event_checks.h).
  if (opt_.events != nullptr) {
    const EventReplay replay = replay_event_log(in_, mesh_, *opt_.events, opt_);
    lap("event_replay");
    if (!lfs_index) lfs_index = std::make_unique<LfsIndex>(in_);
    const EventCheckInput ei{in_, mesh_, report, opt_, *lfs_index, *opt_.events, replay, assumptions};
    report.checks.push_back(replay.check);
    for (const EventCheck* c : event_theorems) {
      const auto t0 = std::chrono::steady_clock::now();
      report.checks.push_back(run_check(*c, ei));
      // Marks it for readers that tabulate the per-event checks apart from the output
      // theorems (experiments/events_table.py).
      report.checks.back().details["per_event"] = true;
      timings[std::string(c->name)] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    lap("event_checks");
  }
  // Every check ends in one verdict (issue #21); the n/a and measured ones name their hypothesis
  // as the registry does, with the input's witness where it is an assumption on the input.
  for (CheckResult& c : report.checks) {
    if (!c.verdict) throw std::logic_error("verify: the check " + c.name + " ended without a verdict");
    complete_unmet(c, assumptions);
  }
  std::size_t used = 0, boundary = 0;
  for (Index v = 0; v < P_.size(); ++v) used += topo_.vertex_used(v);
  for (const auto& e : topo_.edges()) boundary += e.kind == MeshTopology::EdgeKind::Boundary;
  json options{{"constrained", opt_.constrained},
               {"segment_tol", opt_.segment_tol},
               {"segment_ulps", opt_.segment_ulps},
               {"min_angle_deg", opt_.min_angle_deg ? json(*opt_.min_angle_deg) : json(nullptr)},
               {"max_angle_deg", opt_.max_angle_deg ? json(*opt_.max_angle_deg) : json(nullptr)},
               {"theorems", opt_.theorems},
               {"kappa_hat_deg", opt_.kappa_hat_deg ? json(*opt_.kappa_hat_deg) : json(nullptr)},
               {"kappa_deg", opt_.kappa_deg ? json(*opt_.kappa_deg) : json(nullptr)},
               {"integral_gap", opt_.integral_gap},
               {"integral_seconds", opt_.integral_seconds},
               {"integral_to_gap", opt_.integral_to_gap},

               {"augmented", opt_.augmented != nullptr},
               {"events", opt_.events != nullptr},
               {"engine", opt_.engine.empty() ? json(nullptr) : json(opt_.engine)},
               {"augmenter", opt_.augmenter.empty() ? json(nullptr) : json(opt_.augmenter)}};
  report.setup = json{
      {"options", options},
      {"arithmetic",
       "exact, on the coordinates as written: GMP rationals for every reported value, GMP integers over a common "
       "power of two for per-triangle and per-edge signs; angle bounds via MPFR brackets with directed rounding"},
      {"numbering", {{"mesh_first_index", mesh_.first_index}, {"input_first_index", in_.first_index}}},
      {"mesh",
       {{"vertices", P_.size()},
        {"vertices_in_triangles", used},
        {"triangles", mesh_.triangles.size()},
        {"edges", topo_.edges().size()},
        {"boundary_edges", boundary}}},
      {"input",
       {{"points", in_.points.size()},
        {"segments", in_.segments.size()},
        {"holes", in_.holes.size()},
        {"faces", dom_.faces.size()},
        {"domain_area", rational_json(dom_.domain_area2 / 2)},
        {"problems", dom_.problems}}},
      {"input_assumptions", input_assumptions},
      {"sources", opt_.sources},
      {"timings_s", timings}};
  return report;
}


}  // namespace basic

Report verify_mesh(const Pslg& input, const TriMesh& mesh, const Options& options) {
  // With two threads or more the input's exact domain (a function of the input alone) is built
  // on another thread while the Verifier builds the mesh's topology.
  const unsigned threads = options.threads == 0 ? std::thread::hardware_concurrency() : options.threads;
  std::future<InputDomain> domain;
  if (threads >= 2) domain = std::async(std::launch::async, [&input] { return build_input_domain(input); });
  basic::Verifier v(input, mesh, options, threads);
  return v.run(std::move(domain));
}

}  // namespace drlab::verify
