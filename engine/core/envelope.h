// The envelope every JSON drlab writes opens with: the schema it follows and the context it
// was made in, as google/benchmark's JSON output carries a `context` block.
//
//   {"schema": "drlab.run/2",               what the rest of the object means
//    "context": {
//      "drlab_version": "0.1.0",             drlab::kVersion
//      "git_revision": "1a2b3c4d5e6f",       with "-dirty" when the build had uncommitted changes
//      "compiler": {"id": "GNU", "version": "12.2.0"},
//      "build_type": "Release",
//      "cxx_flags": "-O3 -DNDEBUG -Wall ... -ffp-contract=off",
//      "host_name": "...",
//      "num_cpus": 2,                        std::thread::hardware_concurrency (0: unknown)
//      "date": "2024-05-01T12:34:56Z",       ISO 8601, UTC, to the second
//      "date_source": "clock" | "SOURCE_DATE_EPOCH"},
//    ...the schema's own fields...}
//
// `context` is the one part of an output that varies between identical runs of the same
// build on the same input (its date; across machines also host name and core count), so
// comparing two outputs means comparing them without it. When SOURCE_DATE_EPOCH is set
// (seconds since 1970, the reproducible-builds.org convention) the date is that instant
// instead of the clock, and the whole JSON is then byte-identical across runs on one host,
// timings aside. Consumers should ignore unknown fields in `context` as everywhere else.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace drlab {

// The `context` block above, built now.
nlohmann::json output_context();

// {"schema": schema, "context": output_context()}; the caller adds its fields. Json is
// nlohmann::json or nlohmann::ordered_json (the verifier's report keeps insertion order,
// and then "schema" comes first).
template <class Json = nlohmann::json>
Json envelope(const std::string& schema) {
  Json j = Json::object();
  j["schema"] = schema;
  j["context"] = Json(output_context());
  return j;
}

// `j` without its "context" member: what two runs of the same build on the same input
// must agree on byte for byte (timings aside).
template <class Json>
Json without_context(Json j) {
  if (j.is_object()) j.erase("context");
  return j;
}

}  // namespace drlab
