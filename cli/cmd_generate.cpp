// drlab generate: the input families of the thesis and the random corpora.
//
//   drlab generate NAME [--set key=value]... [--seed N] --out FILE.poly
//   drlab generate --list [--json]
//   drlab generate corpus --count N [--seed S] --out DIR
//
// All the work is in generators/ (registry.h: families and parameters; output.h: the files;
// corpus.h: the corpus); this file only maps the command line onto it. Bad parameters (unknown
// family or key, malformed or out-of-range value, a set the family refuses, a result the
// validator rejects) print one message naming family, key and constraint and exit with 2.
#include <charconv>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/common.h"
#include "engine/core/atomic_file.h"
#include "generators/corpus.h"
#include "generators/output.h"
#include "generators/registry.h"

namespace drlab::cli {

namespace {

struct GenerateOptions {
  std::string name;
  std::vector<std::string> sets;
  std::uint64_t seed = 0;
  std::string out;
  std::size_t count = 0;
  bool count_given = false;
  bool list = false;
  bool json = false;
  bool exact = false;
};

int usage_error(const std::string& message) {
  std::cerr << "drlab generate: " << message << '\n';
  return kExitBadInput;
}

int run_generate(const GenerateOptions& o) {
  namespace gen = drlab::generators;
  if (o.list) {
    if (o.json) std::cout << gen::family_list_json().dump(2) << '\n';
    else std::cout << gen::family_list_text();
    return kExitOk;
  }
  if (o.json) return usage_error("--json is only for --list");
  if (o.name.empty()) return usage_error("give a family name, or corpus, or --list (see drlab generate --help)");
  if (o.out.empty()) return usage_error("cannot write '': --out is required and not empty (FILE.poly, or DIR for corpus)");
  try {
    if (o.name == "corpus") {
      if (!o.sets.empty()) return usage_error("corpus takes no --set (its parameters are drawn from the seed)");
      if (!o.count_given) return usage_error("corpus needs --count N");
      // A corpus goes into a new or empty folder: files of an older corpus beside the new
      // manifest would be taken for part of it.
      std::error_code ec;
      if (std::filesystem::is_directory(o.out, ec) && !std::filesystem::is_empty(o.out, ec)) {
        return usage_error(o.out + " is not empty: write a corpus into a new or empty folder");
      }
      nlohmann::json manifest;
      try {
        manifest = gen::write_corpus(o.out, o.count, o.seed, o.exact);
      } catch (const std::filesystem::filesystem_error& e) {
        return usage_error(std::string("cannot write the corpus: ") + e.what());
      } catch (const OutputError& e) {
        return usage_error(std::string("cannot write the corpus: ") + e.what());
      }
      std::cout << "wrote " << manifest["items"].size() << " inputs and " << o.out << "/corpus.json (seed " << o.seed
                << ")\n";
      return kExitOk;
    }
    if (o.count_given) return usage_error("--count is only for corpus");
    if (o.exact) return usage_error("--exact is only for corpus");
    const gen::Generated g = gen::generate(o.name, gen::parse_settings(o.name, o.sets), o.seed);
    // The input is generated and valid; what can still fail is the output path (a missing
    // permission, a directory in the way): a usage problem, not an internal error.
    std::vector<std::string> files;
    const std::string stem = gen::output_stem(o.out);
    // The files a family may write: one that did not exist before and is there after a
    // failed write (the .poly written, then the disk full for the .json) is removed, so a
    // failure leaves nothing half-written under a final name.
    std::vector<std::string> fresh;
    for (const char* suffix : {".poly", ".node", ".ele", ".json"}) {
      std::error_code ec;
      if (!std::filesystem::exists(stem + suffix, ec)) fresh.push_back(stem + suffix);
    }
    try {
      check_output_file(stem + ".poly", /*create_parent=*/true);
      check_output_file(o.out);  // --out itself: not a device (/dev/null) nor a directory
      check_output_file(stem + ".json");
      files = gen::write_generated(g, stem);
    } catch (const std::exception& e) {
      for (const auto& f : fresh) {
        std::error_code ec;
        std::filesystem::remove(f, ec);
      }
      return usage_error(std::string("cannot write '") + o.out + "': " + e.what());
    }
    std::cout << "wrote";
    for (const auto& f : files) std::cout << ' ' << f;
    const auto& ts = g.properties.at("theta_star_deg");
    std::cout << ": " << g.family << ", " << g.pslg.points.size() << " points, " << g.pslg.segments.size()
              << " segments, " << g.pslg.holes.size() << " holes, theta* = "
              << (ts.is_null() ? std::string("none") : gen::shortest(ts.get<double>()) + " degrees") << '\n';
    return kExitOk;
  } catch (const gen::ParameterError& e) {
    return usage_error(e.what());
  }
}

std::string family_names() {
  std::string s;
  for (const auto& f : drlab::generators::families()) s += (s.empty() ? "" : ", ") + f.name;
  return s;
}

}  // namespace

void add_generate_command(CLI::App& app, Runner& run) {
  auto* sub = app.add_subcommand(
      "generate",
      "Write an input of one of the thesis's families (or a random corpus) as a validated .poly with a JSON "
      "sidecar; the same name, parameters and seed give byte-identical files");
  auto o = std::make_shared<GenerateOptions>();
  sub->add_option("name", o->name, "Family name (see --list), or 'corpus'");
  sub->add_option("--set", o->sets,
                  "Parameter as key=value (repeatable; lists comma-separated, e.g. lengths=1,0.7); "
                  "unset parameters take their defaults, which reproduce the family's thesis figure")
      ->expected(1)
      ->allow_extra_args(false)  // one key=value per --set, so `--set k=9 spiral` keeps the name
      ->take_all();
  // strtoull would read "-1" as 2^64 - 1; a seed is written as decimal digits only.
  sub->add_option("--seed", o->seed, "Seed of the random families (recorded for all; default 0)")
      ->check(uint64_digits());
  sub->add_option("--out", o->out,
                  "Output FILE.poly (FILE.json beside it; spiral-mesh also FILE.node, FILE.ele), or DIR for corpus");
  sub->add_option("--count", o->count, "Number of inputs in the corpus")
      ->transform(count_in(kMaxCorpusCount))
      ->each([o](const std::string&) { o->count_given = true; });
  sub->add_flag("--exact", o->exact,
               "With corpus: the exact corpus, every item a pythagorean-fans input on which Assumptions 2.2.1 "
               "(Omega = the hull) and 5.4.1 hold exactly (every 4th also 3.2.1); see generators/corpus.h");
  sub->add_flag("--list", o->list, "List every family with its parameters, defaults, ranges and thesis figure");
  sub->add_flag("--json", o->json, "With --list: print the list as JSON (schema drlab.generate-list/2)");
  sub->footer("Families: " + family_names() +
              ".\nExamples:\n  drlab generate ping-pong --out pp.poly\n"
              "  drlab generate spiral --set k=8 --out spiral8.poly\n"
              "  drlab generate lake --seed 7 --set theta=10 --set corners=3 --out lake.poly\n"
              "  drlab generate corpus --count 100 --seed 1 --out corpus/\n"
              "  drlab generate corpus --exact --count 20 --seed 1 --out exact/\n"
              "Exit status: 0 written, 2 bad parameters (the message names family, key and constraint) or an unusable "
              "--out (the message names it; nothing is left half-written).");
  run = [o]() { return run_generate(*o); };
}

}  // namespace drlab::cli
