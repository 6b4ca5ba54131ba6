// The event log of a refinement run: one record per operation, in order, with enough
// detail to re-check the lemmas of Chapters II–VI without re-running the engine (schema:
// docs/events.md, version kEventSchema). The refinement loop is templated on the sink;
// with NullSink every `if constexpr (Sink::kEnabled)` block compiles away, so a run without
// --events pays nothing for the log (not even building the records).
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <ostream>
#include <streambuf>
#include <string>
#include <thread>
#include <vector>

#include "engine/core/enum_table.h"
#include "engine/core/pslg.h"
#include "engine/state/refine_state.h"

namespace drlab::refine {

// drlab.events/2: §6.1's points on segments are `segment-offcenter` (was `offcenter`), and
// Chew's pre-split points `presplit` (were `augment`).
inline constexpr const char* kEventSchema = "drlab.events/2";

using state::VertexKind;

// An operation of the log: a committed point of some kind, or a rejected candidate.
enum class EventKind : std::uint8_t { Input, Augment, Presplit, Midpoint, SegmentOffCenter, Circumcenter, Rejected, OffCenter };
inline constexpr EnumName<EventKind> kEventKindNames[] = {
    {EventKind::Input, "input"},
    {EventKind::Augment, "augment"},
    {EventKind::Presplit, "presplit"},
    {EventKind::Midpoint, "midpoint"},
    {EventKind::SegmentOffCenter, "segment-offcenter"},
    {EventKind::Circumcenter, "circumcenter"},
    {EventKind::Rejected, "rejected"},
    {EventKind::OffCenter, "offcenter"},
};
constexpr std::string_view to_string(EventKind k) { return name_of(kEventKindNames, k); }
// The event that commits a point of kind k.
constexpr EventKind event_kind(VertexKind k) {
  switch (k) {
    case VertexKind::Input: return EventKind::Input;
    case VertexKind::Augment: return EventKind::Augment;
    case VertexKind::Presplit: return EventKind::Presplit;
    case VertexKind::Midpoint: return EventKind::Midpoint;
    case VertexKind::SegmentOffCenter: return EventKind::SegmentOffCenter;
    case VertexKind::Circumcenter: return EventKind::Circumcenter;
    case VertexKind::OffCenter: return EventKind::OffCenter;
  }
  return EventKind::Input;
}
// Is it a point placed on a subsegment (and so logged with the split's fields)?
constexpr bool is_split(EventKind k) {
  return k == EventKind::Augment || k == EventKind::Presplit || k == EventKind::Midpoint ||
         k == EventKind::SegmentOffCenter;
}

// Why (QUALITY) did not commit a candidate point.
enum class RejectReason : std::uint8_t {
  None,
  Encroaches,     // it encroaches current segments, which are split instead (§2.3)
  OutsideHull,    // it lies outside Ω's triangulation (cannot happen under Assumption 2.2.1(d))
  OutsideDomain,  // it lies in a hole or the exterior (Triangle's domain semantics)
  Precision,      // it rounds onto an existing vertex: the precision floor
  OnSegment,      // it lies exactly on a constrained edge (chew; the others reject it as Encroaches)
};
inline constexpr EnumName<RejectReason> kRejectReasonNames[] = {
    {RejectReason::None, "none"},
    {RejectReason::Encroaches, "encroaches"},
    {RejectReason::OutsideHull, "outside-hull"},
    {RejectReason::OutsideDomain, "outside-domain"},
    {RejectReason::Precision, "precision"},
    {RejectReason::OnSegment, "on-segment"},
};
constexpr std::string_view to_string(RejectReason r) { return name_of(kRejectReasonNames, r); }

// Why a subsegment was split.
enum class SplitCause : std::uint8_t {
  None,
  Encroached,  // a committed point lies in its closed diametral disc (CONFORMALITY)
  Yield,       // a circumcenter considered in (QUALITY) encroached it and was not committed
  Augment,     // a preprocessing augmenter (Chapter IV) placed the point
  Presplit,    // Chew's uniform pre-splitting of segments
  NoYield,     // miller (§6.2): the circumcenter was committed, then the segment split
};
inline constexpr EnumName<SplitCause> kSplitCauseNames[] = {
    {SplitCause::None, "none"},         {SplitCause::Encroached, "encroached"}, {SplitCause::Yield, "yield"},
    {SplitCause::Augment, "augment"},   {SplitCause::Presplit, "presplit"},     {SplitCause::NoYield, "no-yield"},
};
constexpr std::string_view to_string(SplitCause c) { return name_of(kSplitCauseNames, c); }

struct Event {
  std::uint64_t step = 0;
  EventKind kind = EventKind::Input;
  Index id = kNoIndex;  // the committed vertex (none for Rejected)
  Point2 p;
  // Splits and augmenting points.
  int input_segment = -1;
  Index sub_a = kNoIndex, sub_b = kNoIndex;  // the subsegment split
  double radius = 0;                         // half its length; for off-center: shorter piece
  bool imaginary = false;                    // §6.1: the split subsegment was an imaginary input segment
  SplitCause cause = SplitCause::None;
  Index cause_vertex = kNoIndex;   // Encroached: the committed point inside the disc
  std::uint64_t cause_step = 0;    // Yield / NoYield: the step of the circumcenter event
  // Circumcenters (committed or rejected).
  Index tri[3] = {kNoIndex, kNoIndex, kNoIndex};
  double circumradius = 0;
  Index short_a = kNoIndex, short_b = kNoIndex;  // edge opposite the smallest angle
  double min_angle_deg = 0;
  // When the angle that made the triangle bad is not its smallest ((QUALITY') of §5.1 skips
  // small angles opposite midpoint pairs): the edge opposite it and that angle.
  Index bad_a = kNoIndex, bad_b = kNoIndex;
  double bad_angle_deg = 0;
  std::vector<std::pair<Index, Index>> encroached;  // subsegments it encroached
  RejectReason reject_reason = RejectReason::None;    // Rejected: why
  // Every committed point: the nearest previously committed point.
  Index nearest = kNoIndex;
  double nearest_distance = 0;
};

struct NullSink {
  static constexpr bool kEnabled = false;
  void record(const Event&) {}
};

// Writes one JSON object per line with 17 significant digits for doubles. Formatting a
// line costs about half a microsecond (five doubles at 17 digits), as much as the loop
// spends on the operation it describes, so the refinement loop only copies each event
// into a batch and a writer thread formats and writes full batches while the loop goes
// on. One writer, batches in order: the file is the same byte for byte as a synchronous
// write. The stream must not be touched by anyone else until the sink is destroyed,
// which writes what is left and joins the writer.
class JsonlSink {
 public:
  static constexpr bool kEnabled = true;
  explicit JsonlSink(std::ostream& out);
  ~JsonlSink();
  JsonlSink(const JsonlSink&) = delete;
  JsonlSink& operator=(const JsonlSink&) = delete;
  void record(const Event& e) {
    batch_.push_back(e);
    if (batch_.size() >= kBatch) hand_off();
  }

 private:
  static constexpr std::size_t kBatch = 4096;
  void hand_off();
  void write_loop();
  std::ostream& out_;
  std::vector<Event> batch_;    // filled by the refinement loop
  std::vector<Event> pending_;  // handed to the writer
  bool has_pending_ = false;
  bool done_ = false;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::thread writer_;
};

// The event log's size budget (`drlab mesh --max-events-bytes`, docs/events.md): a stream
// buffer in front of the log's file that passes whole lines through until the next would
// take the log over max_bytes, and from then on drops everything. finish() then appends one
// marker line, {"truncated":true,...}, so a reader can tell a cut log from a complete one:
// the log is complete up to the event before the marker. The run itself is not stopped
// (its status stays what the refinement reached). JsonlSink sees the budget through its
// stream's rdbuf() and stops formatting events once it is exhausted, so a cut log costs no
// more time than a short one.
class EventLogBudget : public std::streambuf {
 public:
  EventLogBudget(std::ostream& target, std::uint64_t max_bytes) : target_(target), max_bytes_(max_bytes) {}
  // Bytes and lines passed through (the marker not included).
  [[nodiscard]] std::uint64_t bytes() const { return bytes_; }
  [[nodiscard]] std::uint64_t lines() const { return lines_; }
  [[nodiscard]] bool exhausted() const { return exhausted_.load(std::memory_order_relaxed); }
  [[nodiscard]] std::uint64_t max_bytes() const { return max_bytes_; }
  // Appends the marker line when the budget cut the log; call after the sink is gone.
  void finish();

 protected:
  std::streamsize xsputn(const char* s, std::streamsize n) override;
  int_type overflow(int_type c) override;
  int sync() override { return target_.flush() ? 0 : -1; }

 private:
  std::ostream& target_;
  std::uint64_t max_bytes_;
  std::uint64_t bytes_ = 0;
  std::uint64_t lines_ = 0;
  std::atomic<bool> exhausted_{false};
};

// Keeps events in memory (tests, replay checks).
struct VectorSink {
  static constexpr bool kEnabled = true;
  std::vector<Event> events;
  void record(const Event& e) { events.push_back(e); }
};

}  // namespace drlab::refine
