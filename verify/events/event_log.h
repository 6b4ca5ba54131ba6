// The verifier's own reader of a refinement run's event log (schema drlab.events/2,
// docs/events.md). Part of verify/, the second opinion: it parses the JSON lines itself into
// its own record and includes nothing of engine/refine (whose Event and writer it checks), so
// a field the engine writes wrongly cannot be read "correctly" by shared code.
//
// Only what the log states is read here; what follows from it (the committed point set, the
// current subsegments, each point's nearest predecessor) is recomputed by the replay
// (verify/events/event_replay.h), which compares the two.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/pslg.h"

namespace drlab::verify {

inline constexpr const char* kEventLogSchema = "drlab.events/2";

enum class LoggedKind : std::uint8_t { Input, Augment, Presplit, Midpoint, SegmentOffCenter, Circumcenter, Rejected };
// A point placed on a subsegment (logged with the split's fields).
constexpr bool is_split(LoggedKind k) {
  return k == LoggedKind::Augment || k == LoggedKind::Presplit || k == LoggedKind::Midpoint ||
         k == LoggedKind::SegmentOffCenter;
}
const char* to_string(LoggedKind k);

enum class LoggedCause : std::uint8_t { None, Encroached, Yield, Augment, Presplit, NoYield };
const char* to_string(LoggedCause c);

struct LoggedEvent {
  int line = 0;  // 1-based line of the log
  std::uint64_t step = 0;
  LoggedKind kind = LoggedKind::Input;
  Index id = kNoIndex;  // committed vertex (0-based mesh id); none for rejected
  Point2 p;
  // Splits.
  int input_segment = -1;
  Index sub_a = kNoIndex, sub_b = kNoIndex;
  double radius = 0;
  bool imaginary = false;
  LoggedCause cause = LoggedCause::None;
  Index encroached_by = kNoIndex;
  bool has_yield_step = false;
  std::uint64_t yield_to_step = 0;
  // Circumcenters (committed or rejected).
  Index tri[3] = {kNoIndex, kNoIndex, kNoIndex};
  double circumradius = 0;
  Index short_a = kNoIndex, short_b = kNoIndex;
  double min_angle_deg = 0;
  Index bad_a = kNoIndex, bad_b = kNoIndex;  // when the angle attacked is not the smallest
  double bad_angle_deg = 0;
  std::vector<std::pair<Index, Index>> encroached;
  std::string reason;  // rejected: encroaches, outside-domain, outside-hull, precision, on-segment
  // Committed after the input points.
  Index nearest = kNoIndex;
  double nearest_distance = 0;
};

struct EventLog {
  std::string path;
  std::vector<LoggedEvent> events;
  bool truncated = false;  // the size budget cut it (docs/events.md, "Size budget")
};

// Where the log disagrees with the input it is replayed against (`input`: the PSLG the run
// meshed, DIR/domain.poly). A run's log opens with one `input` event per input point -- ids
// 0 .. n-1, at the input's coordinates, in order -- and has no `input` event after them; every
// later id is then a new point. A log of another input breaks this (fewer or more input points,
// other coordinates), and its later ids alias the input's points: the replay's subsegments
// (the input's segments, between input point ids) would be split at points that are not theirs.
// nullopt when the log agrees (a log cut by its size budget inside the section agrees as far as
// it goes). `line` is the log line of the first disagreement (0: the log is empty).
struct LogMismatch {
  int line = 0;
  std::string message;
};
std::optional<LogMismatch> input_section_mismatch(const EventLog& log, const Pslg& input);

// Reads `path`. Throws InputError (engine/core/diagnostics.h) naming the file and line of
// every malformed line (not JSON, a missing or mistyped field, an unknown kind or cause, a
// step out of order), up to the diagnostics cap; loads nothing then.
EventLog read_event_log(const std::string& path);
// The same from text (tests); `name` stands for the file in messages.
EventLog parse_event_log(const std::string& text, const std::string& name);

}  // namespace drlab::verify
