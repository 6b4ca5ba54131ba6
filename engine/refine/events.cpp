#include "engine/refine/events.h"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <string_view>

namespace drlab::refine {

namespace {
// One event line, built in a reused buffer and written with a single call: the log costs a
// few hundred nanoseconds an event rather than a stream insertion per field.
class Line {
 public:
  explicit Line(std::string& buf) : buf_(buf) { buf_.clear(); }
  Line& raw(std::string_view s) {
    buf_.append(s);
    return *this;
  }
  template <class Int>
  Line& integer(Int v) {
    char tmp[24];
    const auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
    buf_.append(tmp, r.ptr);
    return *this;
  }
  // 17 significant digits (std::to_chars with a precision prints as printf's %.17g), so
  // that doubles round-trip; the same text as format_double.
  Line& real(double v) {
    char tmp[32];
    const auto r = std::to_chars(tmp, tmp + sizeof tmp, v, std::chars_format::general, 17);
    buf_.append(tmp, r.ptr);
    return *this;
  }
  Line& pair(Index a, Index b) { return raw("[").integer(a).raw(",").integer(b).raw("]"); }

 private:
  std::string& buf_;
};

void format_event(const Event& e, std::string& line) {
  Line o(line);
  o.raw("{\"step\":").integer(e.step).raw(",\"kind\":\"").raw(to_string(e.kind)).raw("\"");
  if (e.id != kNoIndex) o.raw(",\"id\":").integer(e.id);
  o.raw(",\"x\":").real(e.p.x).raw(",\"y\":").real(e.p.y);
  if (is_split(e.kind)) {
    o.raw(",\"input_segment\":").integer(e.input_segment).raw(",\"subsegment\":").pair(e.sub_a, e.sub_b);
    o.raw(",\"radius\":").real(e.radius);
    if (e.imaginary) o.raw(",\"imaginary\":true");
    o.raw(",\"cause\":\"").raw(to_string(e.cause)).raw("\"");
    if (e.cause == SplitCause::Encroached && e.cause_vertex != kNoIndex) {
      o.raw(",\"encroached_by\":").integer(e.cause_vertex);
    }
    if (e.cause == SplitCause::Yield || e.cause == SplitCause::NoYield) o.raw(",\"yield_to_step\":").integer(e.cause_step);
  }
  if (e.kind == EventKind::Circumcenter || e.kind == EventKind::OffCenter || e.kind == EventKind::Rejected) {
    o.raw(",\"triangle\":[").integer(e.tri[0]).raw(",").integer(e.tri[1]).raw(",").integer(e.tri[2]);
    o.raw("],\"circumradius\":").real(e.circumradius);
    o.raw(",\"short_edge\":").pair(e.short_a, e.short_b).raw(",\"min_angle_deg\":").real(e.min_angle_deg);
    if (e.bad_a != kNoIndex) {
      o.raw(",\"bad_edge\":").pair(e.bad_a, e.bad_b).raw(",\"bad_angle_deg\":").real(e.bad_angle_deg);
    }
    o.raw(",\"encroached\":[");
    for (std::size_t i = 0; i < e.encroached.size(); ++i) {
      if (i) o.raw(",");
      o.pair(e.encroached[i].first, e.encroached[i].second);
    }
    o.raw("]");
    if (e.kind == EventKind::Rejected) o.raw(",\"reason\":\"").raw(to_string(e.reject_reason)).raw("\"");
  }
  if (e.nearest != kNoIndex) o.raw(",\"nearest\":").integer(e.nearest).raw(",\"nearest_distance\":").real(e.nearest_distance);
  o.raw("}\n");
}

}  // namespace

JsonlSink::JsonlSink(std::ostream& out) : out_(out), writer_([this] { write_loop(); }) { batch_.reserve(kBatch); }

JsonlSink::~JsonlSink() {
  if (!batch_.empty()) hand_off();
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  changed_.notify_all();
  writer_.join();
}

// Waits until the writer has taken the previous batch, then hands over this one.
void JsonlSink::hand_off() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return !has_pending_; });
  pending_.swap(batch_);
  has_pending_ = true;
  lock.unlock();
  changed_.notify_all();
  batch_.clear();
}

std::streamsize EventLogBudget::xsputn(const char* s, std::streamsize n) {
  if (exhausted()) return n;  // dropped: the log is over budget
  const auto size = static_cast<std::uint64_t>(n);
  std::uint64_t take = size;
  if (bytes_ + size > max_bytes_) {
    // Whole lines only: up to the last newline that still fits.
    const std::uint64_t room = max_bytes_ - bytes_;
    take = 0;
    for (std::uint64_t i = room; i > 0; --i) {
      if (s[i - 1] == '\n') {
        take = i;
        break;
      }
    }
    exhausted_.store(true, std::memory_order_relaxed);
  }
  if (take > 0) {
    target_.write(s, static_cast<std::streamsize>(take));
    bytes_ += take;
    lines_ += static_cast<std::uint64_t>(std::count(s, s + take, '\n'));
  }
  return n;
}

EventLogBudget::int_type EventLogBudget::overflow(int_type c) {
  if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
  const char ch = traits_type::to_char_type(c);
  xsputn(&ch, 1);
  return c;
}

void EventLogBudget::finish() {
  if (!exhausted()) return;
  target_ << "{\"truncated\":true,\"reason\":\"event-log budget\",\"max_events_bytes\":" << max_bytes_
          << ",\"events_written\":" << lines_ << "}\n";
}

void JsonlSink::write_loop() {
  std::vector<Event> work;
  std::string text, line;
  auto* budget = dynamic_cast<EventLogBudget*>(out_.rdbuf());
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [this] { return has_pending_ || done_; });
      if (!has_pending_) return;  // done, and nothing left
      work.swap(pending_);
      has_pending_ = false;
    }
    changed_.notify_all();
    if (budget != nullptr && budget->exhausted()) {  // over the log's budget: nothing more is kept
      work.clear();
      continue;
    }
    text.clear();
    for (const Event& e : work) {
      format_event(e, line);
      text += line;
    }
    out_.write(text.data(), static_cast<std::streamsize>(text.size()));
    work.clear();
  }
}

}  // namespace drlab::refine
