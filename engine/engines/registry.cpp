// The rows of the engine registry (see registry.h). One row per engine; the refinement
// engines are run_refined over the policies of engine/policies/, each header of which names
// its thesis section.
#include "engine/engines/registry.h"

#include "engine/core/envelope.h"
#include "engine/engines/augment.h"
#include "engine/engines/cdt.h"
#include "engine/engines/cgal/cgal_engine.h"
#include "engine/engines/refine_with.h"
#include "engine/policies/encroachment.h"
#include "engine/policies/encroachment_chew.h"
#include "engine/policies/quality_adaptive.h"
#include "engine/policies/quality_chew.h"
#include "engine/policies/quality_ruppert.h"
#include "engine/policies/split_midpoint.h"
#include "engine/policies/split_none.h"
#include "engine/policies/split_shells.h"
#include "engine/policies/steiner_circumcenter.h"
#include "engine/policies/steiner_offcenter.h"

namespace drlab::engines {

namespace {

using namespace policies;

// The engines without the loop mesh the augmented PSLG itself when an augmenter is named
// (Chapter IV); the refinement engines insert the same points as logged operations instead.
template <EngineRun (*Run)(const Pslg&, const EngineOptions&)>
EngineRun on_augmented(const Pslg& input, const EngineOptions& o) {
  return Run(augmented_pslg(input, plan_augmentation(input, o.augment, o.augment_unit)), o);
}

template <class Split, class Quality, class Steiner, class Encroach>
constexpr PolicyNames names_of() {
  return {Split::kName, Quality::kName, Steiner::kName, Encroach::kName};
}

template <class Split, class Quality, class Steiner, class Encroach>
EngineRow refinement_row(EngineId id, std::string_view name, std::string_view section, std::string_view description,
                         MinAngleMeaning min_angle, double natural, OutputKind output, AngleGuarantee guarantee) {
  return {id,
          name,
          section,
          description,
          &run_refined<Split, Quality, Steiner, Encroach>,
          names_of<Split, Quality, Steiner, Encroach>(),
          true,
          min_angle,
          natural,
          output,
          guarantee};
}

// ruppert-offcenter has no event log (its row): the log option is dropped, so that a row that
// says "no log" writes none.
EngineRun run_ruppert_offcenter(const Pslg& input, const EngineOptions& o) {
  EngineOptions without_log = o;
  without_log.events = nullptr;
  return run_refined<MidpointSplit, RuppertQuality, OffCenterPoint, DelaunayEncroachment>(input, without_log);
}

// miller's two (CONFORMALITY') split policies (EngineOptions::miller_split): the row's
// policies name the default; run.json's engine_report.policies names the one that ran.
EngineRun run_miller(const Pslg& input, const EngineOptions& o) {
  if (o.miller_split == "shells") {
    return run_refined<OffCenterShellSplit, AdaptiveQuality, CircumcenterPoint, VisibleEncroachment>(input, o);
  }
  if (o.miller_split == "midpoint") {
    return run_refined<MidpointSplit, AdaptiveQuality, CircumcenterPoint, VisibleEncroachment>(input, o);
  }
  throw std::invalid_argument("unknown miller split '" + o.miller_split + "' (shells, midpoint)");
}

std::vector<EngineRow> make_rows() {
  using enum MinAngleMeaning;
  using enum OutputKind;
  return {
      {EngineId::Cdt, "cdt", "§2.3 (its starting point)",
       "the constrained Delaunay triangulation of the input, no Steiner points", &on_augmented<&run_cdt>,
       {}, false, Unused, 20.7, ConstrainedDelaunay, AngleGuarantee::None},
      refinement_row<MidpointSplit, RuppertQuality, CircumcenterPoint, DelaunayEncroachment>(
          EngineId::Ruppert, "ruppert", "§2.3",
          "the Delaunay Refinement Algorithm: (CONFORMALITY) before (QUALITY), midpoint splits; a circumcenter "
          "that encroaches current segments is rejected and they are split (all, or one with --split-one)",
          Kappa, 20.7, ConformingDelaunay, AngleGuarantee::Ruppert),
      refinement_row<ConcentricShellSplit, RuppertQuality, CircumcenterPoint, DelaunayEncroachment>(
          EngineId::RuppertShells, "ruppert-shells", "§4.1",
          "the same with Ruppert's concentric circular shells", Kappa, 20.7, ConformingDelaunay,
          AngleGuarantee::Ruppert),
      // Üngör's off-centers in Ruppert's loop (steiner_offcenter.h). No event log yet: the
      // verifier's replay re-derives circumcenters, not off-centers, so a log it could not
      // check is not offered (drlab mesh --events refuses; the mesh is verified as ruppert's).
      [] {
        EngineRow row = refinement_row<MidpointSplit, RuppertQuality, OffCenterPoint, DelaunayEncroachment>(
            EngineId::RuppertOffCenter, "ruppert-offcenter", "§2.3 with Üngör's off-centers",
            "Ruppert's loop with Üngör's off-centers (Triangle's default point) in place of circumcenters: on the "
            "bisector of a bad triangle's shortest edge, at the circumcenter or nearer, where the triangle it makes "
            "with that edge has an angle a little above κ (Triangle's 0.475 cot(κ/2) from the edge); Üngör (2004) "
            "proves Ruppert's termination bound and size optimality for it",
            Kappa, 20.7, ConformingDelaunay, AngleGuarantee::Ruppert);
        row.event_log = false;
        row.run = &run_ruppert_offcenter;
        return row;
      }(),
      refinement_row<MidpointSplit, AdaptiveQuality, CircumcenterPoint, DelaunayEncroachment>(
          EngineId::Adaptive, "adaptive", "§5.1",
          "the Adaptive Delaunay Refinement Algorithm, (QUALITY'): skips angles opposite midpoint-midpoint edges "
          "across input angles <= 60°",
          KappaHat, 26.45, ConformingDelaunay, AngleGuarantee::Adaptive),
      refinement_row<OffCenterShellSplit, AdaptiveQuality, CircumcenterPoint, DelaunayEncroachment>(
          EngineId::AdaptiveShells, "adaptive-shells", "§6.1",
          "the adaptive test with off-center shell splits on the imaginary input", KappaHat, 26.45,
          ConformingDelaunay, AngleGuarantee::Adaptive),
      // §6.2.1: "We assume that the input conforms to Assumption 5.4.1. This can be enforced
      // with an augmenting preprocessor, or the augments can be integrated with the
      // algorithm." We integrate them as §6.1 does, with off-center shell splits; with
      // --augment the preprocessing route is available as well.
      // With --miller-split midpoint it splits at midpoints instead, as the operation is
      // stated, for inputs that conform to Assumption 5.4.1 already (Theorem 6.2.3's runs).
      {EngineId::Miller, "miller", "§6.2",
       "the runtime-analyzable variant: a constrained Delaunay triangulation throughout, (CONFORMALITY') for "
       "visible encroaching points only, (QUALITY') with the yield conditions of Figure 31; shell splits "
       "integrate the augmenting that §6.2.1's Assumption 5.4.1 requires (--miller-split midpoint: midpoint "
       "splits, for inputs that conform to it already)",
       &run_miller, names_of<OffCenterShellSplit, AdaptiveQuality, CircumcenterPoint, VisibleEncroachment>(), true,
       KappaHat, 26.45, ConstrainedDelaunay, AngleGuarantee::Adaptive},
      refinement_row<NoSplit, ChewQuality, CircumcenterPoint, NoEncroachment>(
          EngineId::Chew, "chew", "§1.2",
          "Chew's first algorithm (1989): segments pre-split into pieces of length in [h, √3 h], then the "
          "circumcenter of every triangle of circumradius > h inserted into a constrained Delaunay triangulation; no "
          "encroachment, no later segment split, no rejection. Promises edges in [h, 2h] and angles in [30°, 120°] "
          "on inputs with θ* >= 30° and no vertices closer than h (engine_report.chew)",
          Unused, 20.7, ConstrainedDelaunay, AngleGuarantee::Chew),
      {EngineId::Cgal, "cgal", "reference peer",
       "CGAL's Delaunay_mesher_2 driven one point at a time under the same budgets, shape bound B = sin²κ, size "
       "bound --max-edge, hole seeds passed",
       &on_augmented<&run_cgal>, {}, false, CgalShapeBound, 20.7, ConstrainedDelaunay, AngleGuarantee::CgalDocumented},
  };
}

}  // namespace

const std::vector<EngineRow>& engine_registry() {
  static const std::vector<EngineRow> rows = make_rows();
  return rows;
}

const EngineRow* find_engine(std::string_view name) {
  for (const EngineRow& r : engine_registry()) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

const EngineRow& engine_row(EngineId id) {
  for (const EngineRow& r : engine_registry()) {
    if (r.id == id) return r;
  }
  throw std::logic_error("engine id without a registry row");
}

EngineId engine_id(std::string_view name) {
  if (const EngineRow* row = find_engine(name)) return row->id;
  throw std::invalid_argument("unknown engine '" + std::string(name) + "' (known: " + engine_names() + ")");
}

std::string engine_names() {
  std::string out;
  for (const EngineRow& r : engine_registry()) out += (out.empty() ? "" : ", ") + std::string(r.name);
  return out;
}

nlohmann::json engine_registry_json() {
  nlohmann::json rows = nlohmann::json::array();
  for (const EngineRow& r : engine_registry()) {
    nlohmann::json policies = nullptr;
    if (!r.policies.split.empty()) {
      policies = {{"split", r.policies.split},
                  {"quality", r.policies.quality},
                  {"steiner", r.policies.steiner},
                  {"encroachment", r.policies.encroachment}};
    }
    rows.push_back({{"name", r.name},
                    {"section", r.section},
                    {"description", r.description},
                    {"policies", policies},
                    {"event_log", r.event_log},
                    {"min_angle", name_of(kMinAngleMeaningNames, r.min_angle)},
                    {"natural_min_angle_deg", r.natural_min_angle_deg},
                    {"output", name_of(kOutputKindNames, r.output)},
                    {"verify_mode", r.output == OutputKind::ConstrainedDelaunay ? "constrained" : "conforming"},
                    {"angle_guarantee", to_string(r.guarantee)}});
  }
  nlohmann::json j = envelope("drlab.engines/1");
  j["engines"] = rows;
  return j;
}

std::string engine_table_markdown() {
  std::string t =
      "| engine | thesis | what | policies: split / quality / Steiner point / encroachment | `--min-angle` | output "
      "(verify mode) | angle guarantee |\n| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const EngineRow& r : engine_registry()) {
    const std::string policies =
        r.policies.split.empty() ? "—"
                                 : std::string(r.policies.split) + " / " + std::string(r.policies.quality) + " / " +
                                       std::string(r.policies.steiner) + " / " + std::string(r.policies.encroachment);
    t += "| `" + std::string(r.name) + "` | " + std::string(r.section) + " | " + std::string(r.description) + " | " +
         policies + " | " + std::string(name_of(kMinAngleMeaningNames, r.min_angle)) + " | " +
         std::string(name_of(kOutputKindNames, r.output)) + " | " + std::string(to_string(r.guarantee)) + " |\n";
  }
  return t;
}

}  // namespace drlab::engines
