#include "engine/core/event_log_reader.h"

#include <cmath>
#include <limits>

namespace drlab {

std::string read_event_log_text(const std::string& path) { return read_bounded_text(path, "event log", kMaxInputBytes); }

JsonLinesReader::JsonLinesReader(const std::string& path) : text_(read_event_log_text(path)), name_(path) {}

JsonLinesReader::JsonLinesReader(std::string text, std::string name) : text_(std::move(text)), name_(std::move(name)) {}

void JsonLinesReader::fail(const std::string& message) const {
  Diagnostics d;
  d.add(name_, line_, message);
  throw InputError(std::move(d));
}

bool JsonLinesReader::next(nlohmann::json& object) {
  while (pos_ < text_.size()) {
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string::npos) end = text_.size();
    const std::string line = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    line_ = next_line_++;
    if (line.empty() || line == "\r") continue;
    object = parse_json_bounded(line, name_, line_);
    if (!object.is_object()) fail("not a JSON object");
    return true;
  }
  return false;
}

namespace {
std::string type_of(const nlohmann::json& v) { return v.type_name(); }
}  // namespace

std::string JsonLinesReader::string_field(const nlohmann::json& o, const char* key) const {
  const auto it = o.find(key);
  if (it == o.end()) fail(std::string("no field \"") + key + "\"");
  if (!it->is_string()) fail(std::string("field \"") + key + "\" is a " + type_of(*it) + ", not a string");
  return it->get<std::string>();
}

double JsonLinesReader::number_field(const nlohmann::json& o, const char* key) const {
  const auto it = o.find(key);
  if (it == o.end()) fail(std::string("no field \"") + key + "\"");
  if (!it->is_number()) fail(std::string("field \"") + key + "\" is a " + type_of(*it) + ", not a number");
  const double v = it->get<double>();
  if (!std::isfinite(v)) fail(std::string("field \"") + key + "\" is not a finite number");
  return v;
}

std::uint64_t JsonLinesReader::count_field(const nlohmann::json& o, const char* key) const {
  const auto it = o.find(key);
  if (it == o.end()) fail(std::string("no field \"") + key + "\"");
  if (!it->is_number_unsigned() && !(it->is_number_integer() && it->get<std::int64_t>() >= 0)) {
    fail(std::string("field \"") + key + "\" is " + it->dump().substr(0, 40) + ", not a non-negative integer");
  }
  return it->get<std::uint64_t>();
}

Index JsonLinesReader::index_field(const nlohmann::json& o, const char* key) const {
  const std::uint64_t v = count_field(o, key);
  if (v >= kNoIndex) fail(std::string("field \"") + key + "\" is " + std::to_string(v) + ", not a vertex id");
  return static_cast<Index>(v);
}

std::pair<Index, Index> JsonLinesReader::index_pair_field(const nlohmann::json& o, const char* key) const {
  const auto it = o.find(key);
  if (it == o.end()) fail(std::string("no field \"") + key + "\"");
  const auto id = [](const nlohmann::json& v) {
    return v.is_number_unsigned() && v.get<std::uint64_t>() < kNoIndex;
  };
  if (!it->is_array() || it->size() != 2 || !id((*it)[0]) || !id((*it)[1])) {
    fail(std::string("field \"") + key + "\" is " + it->dump().substr(0, 60) + ", not a pair of vertex ids");
  }
  return {(*it)[0].get<Index>(), (*it)[1].get<Index>()};
}

}  // namespace drlab
