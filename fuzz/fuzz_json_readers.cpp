// libFuzzer target: the JSON readers of issue 26 -- the suite and search configuration readers
// (experiments/suite/config.cpp, experiments/search/config.cpp), the event-log reader of `drlab replay` and `drlab verify
// --events` (engine/core/event_log_reader.h, verify/events/event_log.h) and the reproducer reader of
// `drlab verify --reproducer` (engine/core/json_input.h, then verify/report/reproducer.h).
//
// The input's first byte picks the reader (mod 3: both configuration readers read the same text,
// each refusing the other's schema); the rest is the file's text. Contract (README,
// "The contract"): a text either loads or is refused with an InputError whose every problem names
// the file, and a reproducer whose embedded input passes the input checks of drlab mesh
// (engines::input_problems) is re-checked without an exception; never another exception, a
// crash, a hang or unbounded memory.
// Deep nesting (the suite's SIGSEGV), numbers beyond double range (its exit 3) and type-confused
// fields (replay's exit 3, the reproducer's raw nlohmann errors; a configuration's {"schema": 1},
// which CI's fuzzing found ending the suite reader by nlohmann's type_error) are what the seeds
// of fuzz/seeds/fuzz_json_readers/ start from.
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/core/diagnostics.h"
#include "engine/core/event_log_reader.h"
#include "engine/core/json_input.h"
#include "engine/engines/domain.h"
#include "experiments/search/search.h"
#include "experiments/suite/suite.h"
#include "fuzz/fuzz_support.h"
#include "verify/events/event_log.h"
#include "verify/report/reproducer.h"

namespace {

using namespace drlab;
using fuzz::violated;

void expect_named(const InputError& e, const std::string& name, const char* reader) {
  if (e.diagnostics().items().empty()) violated(std::string(reader) + ": an InputError without a problem");
  for (const Diagnostic& d : e.diagnostics().items()) {
    if (d.file != name) violated(std::string(reader) + ": a problem that does not name the file", d.str());
  }
}

void suite_config(const std::string& text) {
  suite::Known known;
  known.engines = {"ruppert", "adaptive", "chew", "cdt"};
  known.families = {"ping-pong", "random-polygon"};
  try {
    const suite::Config c = suite::parse_config(text, "fuzz.json", known, false);
    if (c.cases.size() + c.bisections.size() > suite::kMaxCases) violated("suite: more cases than the limit");
  } catch (const InputError& e) {
    expect_named(e, "fuzz.json", "suite");
  } catch (const std::exception& e) {
    violated("suite configuration reader threw other than InputError", e.what());
  }
}

void search_config(const std::string& text) {
  search::Known known;
  known.engines = {"ruppert", "adaptive", "cdt"};
  known.families = {"ping-pong", "recursion-1"};
  known.checks = {"lemma-2.5.6", "lemma-5.4.3", "section-7.4-optimality"};
  known.event_checks = {"lemma-5.4.3"};
  try {
    (void)search::parse_config(text, "search.json", known);
  } catch (const InputError& e) {
    expect_named(e, "search.json", "search");
  } catch (const std::exception& e) {
    violated("search configuration reader threw other than InputError", e.what());
  }
}

void event_logs(const std::string& text) {
  try {
    JsonLinesReader r(text, "events.jsonl");
    nlohmann::json e;
    while (r.next(e)) {
      if (!e.is_object()) violated("JsonLinesReader returned a non-object");
      // The typed fields replay reads, each either read or refused.
      for (const char* key : {"kind", "x", "y", "id", "subsegment"}) {
        try {
          if (std::string(key) == "kind") (void)r.string_field(e, key);
          else if (std::string(key) == "id") (void)r.index_field(e, key);
          else if (std::string(key) == "subsegment") (void)r.index_pair_field(e, key);
          else (void)r.number_field(e, key);
        } catch (const InputError& f) {
          expect_named(f, "events.jsonl", "event log fields");
        }
      }
    }
  } catch (const InputError& e) {
    expect_named(e, "events.jsonl", "event log");
  } catch (const std::exception& e) {
    violated("the shared event-log reader threw other than InputError", e.what());
  }
  try {
    (void)verify::parse_event_log(text, "events.jsonl");
  } catch (const InputError& e) {
    expect_named(e, "events.jsonl", "verify's event log");
  } catch (const std::exception& e) {
    violated("verify's event-log reader threw other than InputError", e.what());
  }
}

void reproducer(const std::string& text) {
  verify::Reproducer r;
  try {
    r = verify::parse_reproducer(text, "reproducer.json");
  } catch (const InputError& e) {
    expect_named(e, "reproducer.json", "reproducer");
    return;
  } catch (const std::exception& e) {
    violated("the reproducer reader threw other than InputError", e.what());
  }
  // The embedded input validated as drlab verify --reproducer validates it; only a usable one
  // is re-checked, and the re-check of a reproducer read so refuses nothing.
  const Diagnostics problems = engines::input_problems(r.input, r.where);
  for (const Diagnostic& d : problems.items()) {
    if (d.file != "reproducer.json") violated("reproducer input: a problem that does not name the file", d.str());
  }
  if (!problems.empty()) return;
  try {
    (void)verify::recheck_reproducer(r);
  } catch (const std::exception& e) {
    violated("the re-check of a reproducer read and validated threw", e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0] % 3) {
    case 0:
      suite_config(text);
      search_config(text);
      break;
    case 1: event_logs(text); break;
    default: reproducer(text); break;
  }
  return 0;
}
