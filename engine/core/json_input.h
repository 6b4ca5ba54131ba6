// Bounded, typed reading of JSON that drlab did not necessarily write itself: suite
// configurations, a suite's case.json found on resume, reproducers, and each line of an event
// log (engine/core/event_log_reader.h). The input contract of the text readers (README, "The
// contract"; engine/core/io.h) holds for JSON too (issue 26):
//  - a file is opened without blocking and must be a regular file or a character device (a
//    FIFO or a socket could block the command past its time limit before a byte is read);
//  - at most kMaxInputBytes per file and kMaxLineBytes per line are read;
//  - nesting deeper than kMaxJsonDepth is refused before nlohmann parses (its parser and its
//    destructor recurse: a 100,000-deep array ended the suite runner by SIGSEGV);
//  - a number outside double range (1e400) is refused with its line, as is any other syntax
//    error (nlohmann reports an overflow as out_of_range, not parse_error, and without a
//    position: it became an internal error, exit 3).
// Every refusal is an InputError naming the file and the line (engine/core/diagnostics.h),
// so the CLI exits 2. Nothing here knows what the JSON means.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/core/diagnostics.h"

namespace drlab {

inline constexpr int kMaxJsonDepth = 256;  // arrays and objects nested; drlab's own files use < 10

// Why `path` cannot be read as an input file without blocking ("" when it can): it does not
// exist, or it is a FIFO, a socket or a directory. Does not open the file.
std::string unreadable_input_reason(const std::string& path);

// The whole file, bounded: at most max_bytes (a larger regular file is refused from its size,
// a longer stream after max_bytes + 1 bytes are read), and no line longer than kMaxLineBytes.
// `what` names the file in messages ("suite configuration", "event log"). Throws InputError.
std::string read_bounded_text(const std::string& path, const std::string& what,
                              std::uint64_t max_bytes = (1ULL << 30));

// Parses `text` (the contents of `name`, whose first line is `first_line`) with the limits
// above. Throws InputError with file:line.
nlohmann::json parse_json_bounded(const std::string& text, const std::string& name, int first_line = 1);
// The same, returning nullopt instead of throwing (a case.json on resume that cannot be
// trusted is rerun, not an error of the command).
std::optional<nlohmann::json> try_parse_json_bounded(const std::string& text);

// read_bounded_text + parse_json_bounded.
nlohmann::json read_json_file(const std::string& path, const std::string& what);

// obj's field `key` as written, of whatever type, or `absent` when obj is not an object or has no
// such field: for a reader that checks the type itself and reports it with the field's line.
// Never nlohmann's value(key, default) on text drlab did not write: it converts the field to the
// default's type, so {"schema": 1} throws type_error (an internal error, exit 3, where the
// contract wants exit 2), and a number beyond int's range converted to int is undefined
// behaviour (CI's fuzzing found the first, in the suite configuration reader).
nlohmann::json field_or(const nlohmann::json& obj, const char* key, nlohmann::json absent);

// The 1-based line where the value at a JSON pointer starts in `text` (0 when it is not there):
// a small scanner over JSON already parsed (by parse_json_bounded: so its nesting is bounded), so
// that a semantic error names a line as a syntax error does. Keeps a reference to `text`.
class JsonLineLocator {
 public:
  explicit JsonLineLocator(const std::string& text) : text_(text) {}
  [[nodiscard]] int line_of(const nlohmann::json::json_pointer& ptr) const;

 private:
  const std::string& text_;
};

// A JSON file read for its fields (a reproducer): bounded as above, and every field read through
// a typed accessor that takes the field's JSON pointer. A field that is missing or of another
// type is an InputError naming the file, the line where the value starts (for a missing field,
// where the nearest enclosing value does), the pointer and what was wanted -- never a nlohmann
// exception (type_error, out_of_range), which would be an internal error, exit 3.
class JsonDocument {
 public:
  using Pointer = nlohmann::json::json_pointer;
  // parse_json_bounded(text, name). Throws InputError.
  JsonDocument(std::string text, std::string name);
  // read_bounded_text(path, what, kMaxInputBytes) parsed as above.
  static JsonDocument read(const std::string& path, const std::string& what);
  JsonDocument(const JsonDocument&) = delete;
  JsonDocument& operator=(const JsonDocument&) = delete;

  [[nodiscard]] const nlohmann::json& root() const { return root_; }
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] int line_of(const Pointer& p) const;
  [[noreturn]] void fail(const Pointer& p, const std::string& message) const;

  [[nodiscard]] bool has(const Pointer& p) const { return root_.contains(p); }
  const nlohmann::json& value(const Pointer& p, const char* wanted) const;  // present, of any type
  const nlohmann::json& object(const Pointer& p) const;
  // An array; with `size`, of exactly that many elements.
  const nlohmann::json& array(const Pointer& p, std::optional<std::size_t> size = std::nullopt) const;
  std::string string(const Pointer& p) const;
  double number(const Pointer& p) const;  // a finite number
  bool boolean(const Pointer& p) const;
  std::uint64_t count(const Pointer& p) const;  // a non-negative integer

 private:
  std::string text_;
  std::string name_;
  nlohmann::json root_;
  JsonLineLocator where_{text_};
};

}  // namespace drlab
