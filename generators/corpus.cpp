#include "generators/corpus.h"

#include <algorithm>
#include <cmath>
#include <charconv>
#include <cstdio>
#include <filesystem>

#include "engine/core/atomic_file.h"
#include "engine/core/envelope.h"
#include "generators/output.h"
#include "generators/random.h"
#include "generators/registry.h"

namespace drlab::generators {

const std::vector<std::string>& corpus_families() {
  static const std::vector<std::string> f = {"random-polygon", "random-segments", "small-angle-fan", "lake"};
  return f;
}

namespace {

std::string num(double v) { return shortest(v); }
std::string num(std::int64_t v) { return std::to_string(v); }

// Rounded to 3 significant decimals so that the parameters read well (to_chars/from_chars:
// exact and locale-independent).
double round3(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 3);
  double out = 0;
  std::from_chars(buf, r.ptr, out);
  return out;
}

}  // namespace

CorpusItem corpus_item(std::uint64_t seed, std::size_t index, int redraw) {
  CorpusItem item;
  item.index = index;
  item.family = corpus_families()[index % corpus_families().size()];
  Rng rng(sub_seed(sub_seed(seed, index), static_cast<std::uint64_t>(redraw)));
  item.seed = rng.next();
  auto& s = item.settings;
  if (item.family == "random-polygon") {
    const std::int64_t v = rng.between(8, 160);
    s["vertices"] = num(v);
    s["holes"] = num(rng.between(0, std::min<std::int64_t>(3, v / 8)));
    s["roughness"] = num(round3(rng.uniform(0, 0.8)));
    s["min_angle"] = num(round3(rng.uniform(2, 15)));
  } else if (item.family == "random-segments") {
    s["count"] = num(rng.between(5, 120));
    const double lmax = round3(rng.uniform(0.05, 0.25));
    s["length_max"] = num(lmax);
    s["length_min"] = num(round3(lmax * rng.uniform(0.1, 0.8)));
  } else if (item.family == "small-angle-fan") {
    const std::int64_t m = rng.between(2, 12);
    const double amin = round3(rng.uniform(0.5, 10));
    const double cap = std::min(60.0, (360.0 - amin) / static_cast<double>(m - 1));
    s["m"] = num(m);
    s["angle_min"] = num(amin);
    s["angle_max"] = num(std::max(amin, std::floor(rng.uniform(amin, cap) * 100) / 100));
    s["rotation"] = num(round3(rng.uniform(0, 359)));
  } else {  // lake
    const std::int64_t v = rng.between(40, 600);
    s["vertices"] = num(v);
    s["islands"] = num(rng.between(0, std::min<std::int64_t>(6, v / 40)));
    s["theta"] = num(round3(rng.uniform(5, 30)));
    s["corners"] = num(rng.between(1, 3));
    s["roughness"] = num(round3(rng.uniform(0.3, 0.8)));
    s["aspect"] = num(round3(rng.uniform(0.4, 1)));
  }
  char name[32];
  std::snprintf(name, sizeof name, "%04zu-", index);
  item.name = name + item.family;
  return item;
}

CorpusItem exact_corpus_item(std::uint64_t seed, std::size_t index, int redraw) {
  CorpusItem item;
  item.index = index;
  item.family = "pythagorean-fans";
  // A stream apart from the thesis corpus's (stream 0x65786163 = "exac").
  Rng rng(sub_seed(sub_seed(sub_seed(seed, 0x65786163ULL), index), static_cast<std::uint64_t>(redraw)));
  item.seed = rng.next();
  auto& s = item.settings;
  s["cols"] = num(rng.between(2, 4));
  s["rows"] = num(rng.between(2, 4));
  s["levels"] = num(rng.between(2, 5));
  s["boundary_fans"] = rng.below(4) == 0 ? "false" : "true";
  if (index % 4 == 3) {  // Assumption 3.2.1 as well (see pythagorean_fans.cpp)
    const std::int64_t kmax = rng.between(3, 6);
    s["spokes_min"] = num(rng.between(2, kmax));
    s["spokes_max"] = num(kmax);
    s["angle_min"] = num(std::floor(rng.uniform(45, 50) * 100) / 100);
  } else {
    const std::int64_t kmin = rng.between(2, 4);
    s["spokes_min"] = num(kmin);
    s["spokes_max"] = num(rng.between(kmin + 1, 10));
    s["angle_min"] = num(std::floor(rng.uniform(2, 6) * 100) / 100);
  }
  s["tight_window"] = "1";
  char name[32];
  std::snprintf(name, sizeof name, "%04zu-", index);
  item.name = name + item.family;
  return item;
}

nlohmann::json write_corpus(const std::string& dir, std::size_t count, std::uint64_t seed, bool exact) {
  std::filesystem::create_directories(dir);
  nlohmann::json items = nlohmann::json::array();
  for (std::size_t i = 0; i < count; ++i) {
    std::string last_error;
    bool done = false;
    for (int redraw = 0; redraw < 16 && !done; ++redraw) {
      const CorpusItem item = exact ? exact_corpus_item(seed, i, redraw) : corpus_item(seed, i, redraw);
      try {
        const Generated g = generate(item.family, item.settings, item.seed);
        write_generated(g, (std::filesystem::path(dir) / item.name).string());
        items.push_back({{"index", i},
                         {"file", item.name + ".poly"},
                         {"family", g.family},
                         {"params", g.params},
                         {"seed", g.seed},
                         {"counts", {{"points", g.pslg.points.size()},
                                     {"segments", g.pslg.segments.size()},
                                     {"holes", g.pslg.holes.size()}}},
                         {"theta_star_deg", g.properties.at("theta_star_deg")},
                         {"redraws", redraw},
                         {"command", command_line(g)}});
        done = true;
      } catch (const ParameterError& e) {
        last_error = e.what();
      }
    }
    if (!done)
      throw ParameterError("corpus: item " + std::to_string(i) + " could not be generated in 16 draws: " + last_error);
  }
  nlohmann::json manifest = envelope(kCorpusSchema);
  if (exact) {
    manifest.update({{"kind", "exact"},
                     {"count", count},
                     {"seed", seed},
                     {"families", std::vector<std::string>{"pythagorean-fans"}},
                     {"items", items}});
  } else {
    manifest.update({{"count", count}, {"seed", seed}, {"families", corpus_families()}, {"items", items}});
  }
  const std::string path = (std::filesystem::path(dir) / "corpus.json").string();
  write_file_atomically(path, manifest.dump(2) + "\n");
  return manifest;
}

}  // namespace drlab::generators
