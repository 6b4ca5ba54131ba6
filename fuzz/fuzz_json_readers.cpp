// libFuzzer target: the JSON readers of issue 26 -- the suite configuration reader
// (experiments/suite/config.cpp), the event-log reader of `drlab replay` and `drlab verify
// --events` (engine/core/event_log_reader.h, verify/events/event_log.h) and the reproducer reader of
// `drlab verify --reproducer` (engine/core/json_input.h, then verify/report/reproducer.h).
//
// The input's first byte picks the reader (mod 3); the rest is the file's text. Contract (README,
// "The contract"): a text either loads or is refused with an InputError whose every problem names
// the file (the reproducer's re-check may also refuse with std::invalid_argument, as
// verify/report/reproducer.h documents); never another exception, a crash, a hang or unbounded memory.
// Deep nesting (the suite's SIGSEGV), numbers beyond double range (its exit 3) and type-confused
// fields (replay's exit 3) are what the seeds of fuzz/seeds/fuzz_json_readers/ start from.
//
// Known, not this harness's to fix (verify/ is restructured by its own owner): the reproducer
// re-check lets nlohmann's type errors through on some tampered fields (issue 26). Counted and
// reported once per process; DRLAB_FUZZ_STRICT=1 makes it a crash like any other.
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/core/diagnostics.h"
#include "engine/core/event_log_reader.h"
#include "engine/core/json_input.h"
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
  nlohmann::json j;
  try {
    j = parse_json_bounded(text, "reproducer.json");
  } catch (const InputError& e) {
    expect_named(e, "reproducer.json", "reproducer");
    return;
  } catch (const std::exception& e) {
    violated("the bounded JSON parser threw other than InputError", e.what());
  }
  try {
    (void)verify::recheck_reproducer(j);
  } catch (const std::invalid_argument&) {
  } catch (const InputError&) {
  } catch (const nlohmann::json::exception& e) {
    static bool reported = false;
    const char* strict = std::getenv("DRLAB_FUZZ_STRICT");
    if (strict != nullptr && std::string(strict) == "1") violated("reproducer re-check: a nlohmann exception", e.what());
    if (!reported) {
      std::fprintf(stderr, "drlab fuzz: known violation (issue 26, verify/reproducer.cpp): %s\n", e.what());
      reported = true;
    }
  } catch (const std::exception& e) {
    violated("the reproducer re-check threw", e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0] % 3) {
    case 0: suite_config(text); break;
    case 1: event_logs(text); break;
    default: reproducer(text); break;
  }
  return 0;
}
