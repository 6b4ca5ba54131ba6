// The one bounded, typed JSON-lines reader of event logs (docs/events.md), shared by
// `drlab replay` (engine/engines/replay.cpp) and `drlab verify --events` (verify/event_log.cpp).
// It knows no geometry and no event semantics -- those stay with each reader (the verifier's
// record is its own second opinion) -- only the contract every input reader keeps (issue 26):
// the file bounded (kMaxInputBytes; no line over kMaxLineBytes; a FIFO refused rather than
// waited on), every line a JSON object within the depth and number limits of
// engine/core/json_input.h, and every field read with its type checked, so that a
// type-confused field (`"kind": 1`, `"id": "4"`, `"y": [0.5]`, `"subsegment": [0, "1"]`) is an
// InputError naming file and line (exit 2), never a nlohmann type_error (exit 3).
#pragma once

#include <cstdint>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "engine/core/io.h"
#include "engine/core/json_input.h"
#include "engine/core/pslg.h"

namespace drlab {

// The bounded text of an event log (read_bounded_text with the input limits).
std::string read_event_log_text(const std::string& path);

class JsonLinesReader {
 public:
  // Reads the whole file now (bounded); throws InputError.
  explicit JsonLinesReader(const std::string& path);
  // From text already read (`name` stands for the file in messages).
  JsonLinesReader(std::string text, std::string name);

  // The next non-empty line as a JSON object; false at the end. Throws InputError (with the
  // line) when the line is not a JSON object within the limits.
  bool next(nlohmann::json& object);
  // The 1-based line of the object next() returned last.
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] const std::string& name() const { return name_; }
  // An InputError at the current line.
  [[noreturn]] void fail(const std::string& message) const;

  // Typed fields of the current object; each throws InputError at the current line naming
  // the field and the type wanted when the field is missing or of another type.
  std::string string_field(const nlohmann::json& o, const char* key) const;
  double number_field(const nlohmann::json& o, const char* key) const;  // finite
  Index index_field(const nlohmann::json& o, const char* key) const;    // integer in [0, 2^32 - 2]
  std::uint64_t count_field(const nlohmann::json& o, const char* key) const;  // non-negative integer
  std::pair<Index, Index> index_pair_field(const nlohmann::json& o, const char* key) const;

 private:
  std::string text_;
  std::string name_;
  std::size_t pos_ = 0;
  int next_line_ = 1;
  int line_ = 0;
};

}  // namespace drlab
