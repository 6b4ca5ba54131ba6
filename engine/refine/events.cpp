#include "engine/refine/events.h"

#include <nlohmann/json.hpp>

#include "engine/core/io.h"

namespace drlab::refine {

const char* to_string(VertexKind k) {
  switch (k) {
    case VertexKind::Input: return "input";
    case VertexKind::Augment: return "augment";
    case VertexKind::Midpoint: return "midpoint";
    case VertexKind::OffCenter: return "offcenter";
    case VertexKind::Circumcenter: return "circumcenter";
  }
  return "?";
}

const char* to_string(EventKind k) {
  switch (k) {
    case EventKind::Input: return "input";
    case EventKind::Augment: return "augment";
    case EventKind::Midpoint: return "midpoint";
    case EventKind::OffCenter: return "offcenter";
    case EventKind::Circumcenter: return "circumcenter";
    case EventKind::Rejected: return "rejected";
  }
  return "?";
}

const char* to_string(SplitCause c) {
  switch (c) {
    case SplitCause::None: return "none";
    case SplitCause::Encroached: return "encroached";
    case SplitCause::Yield: return "yield";
    case SplitCause::Augment: return "augment";
    case SplitCause::Presplit: return "presplit";
    case SplitCause::NoYield: return "no-yield";
  }
  return "?";
}

namespace {
// Doubles are written as JSON numbers with 17 significant digits, so that they round-trip.
void put_num(std::ostream& out, double v) { out << format_double(v); }
}  // namespace

void JsonlSink::record(const Event& e) {
  std::ostream& o = out_;
  o << "{\"step\":" << e.step << ",\"kind\":\"" << to_string(e.kind) << "\"";
  if (e.id != kNoIndex) o << ",\"id\":" << e.id;
  o << ",\"x\":";
  put_num(o, e.p.x);
  o << ",\"y\":";
  put_num(o, e.p.y);
  const bool split = e.kind == EventKind::Midpoint || e.kind == EventKind::OffCenter || e.kind == EventKind::Augment;
  if (split) {
    o << ",\"input_segment\":" << e.input_segment << ",\"subsegment\":[" << e.sub_a << "," << e.sub_b << "]";
    o << ",\"radius\":";
    put_num(o, e.radius);
    o << ",\"cause\":\"" << to_string(e.cause) << "\"";
    if (e.cause == SplitCause::Encroached && e.cause_vertex != kNoIndex) o << ",\"encroached_by\":" << e.cause_vertex;
    if (e.cause == SplitCause::Yield || e.cause == SplitCause::NoYield) o << ",\"yield_to_step\":" << e.cause_step;
  }
  if (e.kind == EventKind::Circumcenter || e.kind == EventKind::Rejected) {
    o << ",\"triangle\":[" << e.tri[0] << "," << e.tri[1] << "," << e.tri[2] << "],\"circumradius\":";
    put_num(o, e.circumradius);
    o << ",\"short_edge\":[" << e.short_a << "," << e.short_b << "],\"min_angle_deg\":";
    put_num(o, e.min_angle_deg);
    o << ",\"encroached\":[";
    for (std::size_t i = 0; i < e.encroached.size(); ++i) {
      o << (i ? "," : "") << "[" << e.encroached[i].first << "," << e.encroached[i].second << "]";
    }
    o << "]";
    if (!e.reject_reason.empty()) o << ",\"reason\":\"" << e.reject_reason << "\"";
  }
  if (e.nearest != kNoIndex) {
    o << ",\"nearest\":" << e.nearest << ",\"nearest_distance\":";
    put_num(o, e.nearest_distance);
  }
  o << "}\n";
}

}  // namespace drlab::refine
