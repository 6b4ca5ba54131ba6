#include "verify/events/event_log.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string_view>

#include "engine/core/diagnostics.h"
#include "engine/core/event_log_reader.h"
#include "engine/core/io.h"

namespace drlab::verify {

namespace {

constexpr std::pair<LoggedKind, const char*> kKinds[] = {
    {LoggedKind::Input, "input"},         {LoggedKind::Augment, "augment"},
    {LoggedKind::Presplit, "presplit"},   {LoggedKind::Midpoint, "midpoint"},
    {LoggedKind::SegmentOffCenter, "segment-offcenter"}, {LoggedKind::Circumcenter, "circumcenter"},
    {LoggedKind::Rejected, "rejected"},
};
constexpr std::pair<LoggedCause, const char*> kCauses[] = {
    {LoggedCause::None, "none"},         {LoggedCause::Encroached, "encroached"}, {LoggedCause::Yield, "yield"},
    {LoggedCause::Augment, "augment"},   {LoggedCause::Presplit, "presplit"},     {LoggedCause::NoYield, "no-yield"},
};

// A field error: the line's message names the field and what was expected.
struct FieldError {
  std::string message;
};

using nlohmann::json;

const json& field(const json& j, const char* name) {
  const auto it = j.find(name);
  if (it == j.end()) throw FieldError{std::string("missing field '") + name + "'"};
  return *it;
}
double number(const json& j, const char* name) {
  const json& v = field(j, name);
  if (!v.is_number()) throw FieldError{std::string("field '") + name + "' is not a number"};
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw FieldError{std::string("field '") + name + "' is not finite"};
  return x;
}
std::uint64_t count(const json& v, const char* name) {
  if (!v.is_number_unsigned()) throw FieldError{std::string("field '") + name + "' is not a nonnegative integer"};
  return v.get<std::uint64_t>();
}
Index vertex(const json& v, const char* name) {
  const std::uint64_t x = count(v, name);
  if (x >= kNoIndex) throw FieldError{std::string("field '") + name + "' is out of range"};
  return static_cast<Index>(x);
}
std::pair<Index, Index> pair_of(const json& v, const char* name) {
  if (!v.is_array() || v.size() != 2) throw FieldError{std::string("field '") + name + "' is not a pair [a, b]"};
  return {vertex(v[0], name), vertex(v[1], name)};
}

LoggedEvent parse_event(const json& j) {
  LoggedEvent e;
  e.step = count(field(j, "step"), "step");
  const json& kind = field(j, "kind");
  if (!kind.is_string()) throw FieldError{"field 'kind' is not a string"};
  bool known = false;
  for (const auto& [k, name] : kKinds) {
    if (kind.get<std::string>() == name) {
      e.kind = k;
      known = true;
    }
  }
  if (!known) throw FieldError{"unknown kind '" + kind.get<std::string>() + "'"};
  e.p = {number(j, "x"), number(j, "y")};
  if (e.kind != LoggedKind::Rejected) e.id = vertex(field(j, "id"), "id");
  if (is_split(e.kind)) {
    const std::uint64_t s = count(field(j, "input_segment"), "input_segment");
    if (s > static_cast<std::uint64_t>(std::numeric_limits<int>::max())) throw FieldError{"input_segment out of range"};
    e.input_segment = static_cast<int>(s);
    std::tie(e.sub_a, e.sub_b) = pair_of(field(j, "subsegment"), "subsegment");
    e.radius = number(j, "radius");
    if (const auto it = j.find("imaginary"); it != j.end()) {
      if (!it->is_boolean()) throw FieldError{"field 'imaginary' is not a boolean"};
      e.imaginary = it->get<bool>();
    }
    const json& cause = field(j, "cause");
    if (!cause.is_string()) throw FieldError{"field 'cause' is not a string"};
    known = false;
    for (const auto& [c, name] : kCauses) {
      if (cause.get<std::string>() == name) {
        e.cause = c;
        known = true;
      }
    }
    if (!known || e.cause == LoggedCause::None) throw FieldError{"unknown cause '" + cause.get<std::string>() + "'"};
    if (e.cause == LoggedCause::Encroached) e.encroached_by = vertex(field(j, "encroached_by"), "encroached_by");
    if (e.cause == LoggedCause::Yield || e.cause == LoggedCause::NoYield) {
      e.yield_to_step = count(field(j, "yield_to_step"), "yield_to_step");
      e.has_yield_step = true;
    }
  }
  if (e.kind == LoggedKind::Circumcenter || e.kind == LoggedKind::Rejected) {
    const json& t = field(j, "triangle");
    if (!t.is_array() || t.size() != 3) throw FieldError{"field 'triangle' is not three vertex ids"};
    for (int i = 0; i < 3; ++i) e.tri[i] = vertex(t[i], "triangle");
    e.circumradius = number(j, "circumradius");
    std::tie(e.short_a, e.short_b) = pair_of(field(j, "short_edge"), "short_edge");
    e.min_angle_deg = number(j, "min_angle_deg");
    if (j.contains("bad_edge")) {
      std::tie(e.bad_a, e.bad_b) = pair_of(j.at("bad_edge"), "bad_edge");
      e.bad_angle_deg = number(j, "bad_angle_deg");
    }
    const json& enc = field(j, "encroached");
    if (!enc.is_array()) throw FieldError{"field 'encroached' is not a list of pairs"};
    for (const json& s : enc) e.encroached.push_back(pair_of(s, "encroached"));
  }
  if (e.kind == LoggedKind::Rejected) {
    const json& r = field(j, "reason");
    if (!r.is_string()) throw FieldError{"field 'reason' is not a string"};
    e.reason = r.get<std::string>();
  }
  // Refinement's points carry their nearest predecessor; preprocessing points (augment,
  // presplit) are placed before refinement and may not.
  const bool refinement = e.kind == LoggedKind::Midpoint || e.kind == LoggedKind::SegmentOffCenter ||
                          e.kind == LoggedKind::Circumcenter;
  if (refinement || (e.kind != LoggedKind::Rejected && e.kind != LoggedKind::Input && j.contains("nearest"))) {
    e.nearest = vertex(field(j, "nearest"), "nearest");
    e.nearest_distance = number(j, "nearest_distance");
  }
  return e;
}

}  // namespace

const char* to_string(LoggedKind k) {
  for (const auto& [kind, name] : kKinds) {
    if (kind == k) return name;
  }
  return "?";
}
const char* to_string(LoggedCause c) {
  for (const auto& [cause, name] : kCauses) {
    if (cause == c) return name;
  }
  return "?";
}

EventLog parse_event_log(const std::string& text, const std::string& name) {
  EventLog log;
  log.path = name;
  Diagnostics problems;
  std::istringstream in(text);
  std::string line;
  int number_of_line = 0;
  while (std::getline(in, line)) {
    ++number_of_line;
    if (line.empty()) continue;
    if (log.truncated) {
      problems.add(name, number_of_line, "a line after the size budget's marker");
      break;
    }
    const json j = json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded() || !j.is_object()) {
      problems.add(name, number_of_line, "not a JSON object");
      if (problems.full()) break;
      continue;
    }
    if (j.contains("truncated") && !j.contains("kind")) {
      log.truncated = true;
      continue;
    }
    try {
      LoggedEvent e = parse_event(j);
      e.line = number_of_line;
      if (e.step != log.events.size()) {
        problems.add(name, number_of_line,
                     "step " + std::to_string(e.step) + " where " + std::to_string(log.events.size()) +
                         " comes next (steps are 0, 1, 2, ... in the order performed)");
      }
      log.events.push_back(std::move(e));
    } catch (const FieldError& f) {
      problems.add(name, number_of_line, f.message);
    }
    if (problems.full()) break;
  }
  if (!problems.empty()) throw InputError(std::move(problems));
  return log;
}

std::optional<LogMismatch> input_section_mismatch(const EventLog& log, const Pslg& input) {
  const std::size_t n = input.points.size();
  const auto at = [](const Point2& p) {
    std::string s(1, '(');  // appended: GCC 12's -Wrestrict misfires on "(" + std::string
    s.append(format_double(p.x)).append(", ").append(format_double(p.y)).append(1, ')');
    return s;
  };
  // The input point with 0-based id v, as the input file numbers it.
  const auto named = [&](std::size_t v) {
    return "input point " + std::to_string(v) + " (number " + std::to_string(static_cast<long long>(v) + input.first_index) +
           " in the input)";
  };
  const std::string another = " -- the log is not of a run on this input";
  for (std::size_t k = 0; k < log.events.size(); ++k) {
    const LoggedEvent& e = log.events[k];
    if (k < n && e.kind != LoggedKind::Input) {
      return LogMismatch{e.line, "the log has " + std::to_string(k) + " input point(s) and the input " +
                                     std::to_string(n) + ": event " + std::to_string(k) + " is a '" + to_string(e.kind) +
                                     "' where " + named(k) + " should be" + another};
    }
    if (k < n && e.id != k) {
      return LogMismatch{e.line, "an input event with id " + std::to_string(e.id) + " where " + named(k) + " should be" +
                                     another};
    }
    if (k < n && !(e.p == input.points[k])) {
      return LogMismatch{e.line, named(k) + " is logged at " + at(e.p) + " but is at " + at(input.points[k]) +
                                     " in the input" + another};
    }
    if (k >= n && e.kind == LoggedKind::Input) {
      return LogMismatch{e.line, "an input event (id " + std::to_string(e.id) + ") after the input's " +
                                     std::to_string(n) + " points: the log has more input points than the input" +
                                     another};
    }
  }
  if (log.events.size() < n && !log.truncated) {
    return LogMismatch{log.events.empty() ? 0 : log.events.back().line,
                       "the log ends after " + std::to_string(log.events.size()) + " event(s), before " +
                           named(log.events.size()) + another};
  }
  return std::nullopt;
}

EventLog read_event_log(const std::string& path) {
  // The file through engine/core's bounded reader, shared with drlab replay (issue 26: 1 GiB
  // file and 1 MiB line limits, a FIFO refused); the lines are parsed here, as before.
  return parse_event_log(read_event_log_text(path), path);
}

}  // namespace drlab::verify
