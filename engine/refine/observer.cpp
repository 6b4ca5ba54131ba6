#include "engine/refine/observer.h"

#include <cmath>
#include <set>

namespace drlab::refine {

// Which input segments and vertices the shrinking cycle runs through, and by how much the
// shortest subsegment shrinks per cycle.
nlohmann::json ShrinkTracker::diagnostics(const state::RefineState& st) const {
  const std::vector<ShrinkRecord>& rec = records_;
  nlohmann::json d = nlohmann::json::object();
  if (rec.empty()) return d;
  d["shortest_subsegment"] = {{"length", rec.back().length}, {"step", rec.back().step},
                              {"input_segment", rec.back().input_segment}};
  nlohmann::json samples = nlohmann::json::array();
  const std::size_t n = rec.size(), want = 32;
  for (std::size_t i = 0; i < std::min(n, want); ++i) {
    const std::size_t k = n <= want ? i : (i * (n - 1)) / (want - 1);
    samples.push_back({{"step", rec[k].step}, {"length", rec[k].length}, {"input_segment", rec[k].input_segment}});
  }
  d["shortest_subsegment_samples"] = samples;
  d["new_minimum_count"] = n;
  // The cycle: the smallest period p of the input-segment sequence over the last records
  // (at most 96, and only the later half of a short run, so that the transient before the
  // cycle sets in, e.g. a first cascade over every segment, is not part of the test).
  const std::size_t window = std::min<std::size_t>(n / 2, 96);
  std::size_t period = 0;
  for (std::size_t p = 1; p <= window / 3 && period == 0; ++p) {
    bool ok = true;
    for (std::size_t i = n - window + p; i < n && ok; ++i) ok = rec[i].input_segment == rec[i - p].input_segment;
    if (ok) period = p;
  }
  if (period > 0 && n > period) {
    // Measured over the window's whole periods, where the cycle is known to run.
    const std::size_t cycles = (window - 1) / period;
    const double ratio =
        std::pow(rec.back().length / rec[n - 1 - period * cycles].length, 1.0 / static_cast<double>(cycles));
    std::set<int> segs;
    for (std::size_t i = n - period; i < n; ++i) segs.insert(rec[i].input_segment);
    std::set<Index> verts;
    nlohmann::json seg_list = nlohmann::json::array();
    for (int s : segs) {
      const auto& in = st.input_segments[static_cast<std::size_t>(s)];
      seg_list.push_back({{"input_segment", s}, {"endpoints", {in.a, in.b}}});
    }
    for (int s : segs) {
      for (int t : segs) {
        if (s < t) {
          const Index x = st.shared_input_endpoint(s, t);
          if (x != kNoIndex) verts.insert(x);
        }
      }
    }
    d["cycle"] = {{"input_segments", seg_list},
                  {"shared_input_vertices", std::vector<Index>(verts.begin(), verts.end())},
                  {"new_minima_per_cycle", period},
                  {"shrink_ratio_per_cycle", ratio}};
  } else {
    d["cycle"] = nullptr;
  }
  return d;
}

}  // namespace drlab::refine
