// Readers and writers for Triangle's .node, .ele, .poly and .edge formats (see io.h).
//
// Reading is organised as a small recursive-descent parser over "records": a record is a
// non-blank line with its '#' comment removed, split into whitespace-separated fields.
// Each section (vertices, segments, holes, regions, triangles, edges) is a header record
// followed by one record per item. Every problem goes to a Diagnostics with file and
// 1-based line; parsing goes on wherever the structure still makes sense, so one run
// reports many problems, and the public entry points throw InputError at the end if any
// were found. Nothing is ever reserved from a header count: items are appended as their
// lines are read, so a header promising 10^12 vertices fails at end of file, cheaply.
#include "engine/core/io.h"
#include "engine/core/json_input.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <memory>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "engine/core/atomic_file.h"
#include "engine/core/diagnostics.h"

namespace drlab {

namespace {

// ---------------------------------------------------------------------------------------
// Records
// ---------------------------------------------------------------------------------------

struct Record {
  int line = 0;                          // 1-based physical line number
  std::vector<std::string_view> fields;  // views into the LineSource buffer
};

// Yields records from a stream and owns the diagnostics context (file name).
class LineSource {
 public:
  LineSource(std::istream& in, std::string name, Diagnostics& diag)
      : in_(in), name_(std::move(name)), diag_(diag) {}

  // Next non-blank, non-comment line; false at end of input, or once an input limit
  // (kMaxLineBytes, kMaxInputBytes: io.h) was exceeded, which is reported. The returned
  // fields stay valid until the next call.
  bool next(Record& r) {
    while (read_line()) {
      ++line_;
      if (line_ == 1 && buffer_.starts_with("\xEF\xBB\xBF")) buffer_.remove_prefix(3);  // UTF-8 BOM
      split(r);
      if (!r.fields.empty()) {
        r.line = line_;
        seen_content_ = true;
        return true;
      }
    }
    if (in_.bad() && !stopped_) error(line_, "read error");
    return false;
  }

  // True once a limit stopped the reading (callers then add no "truncated" message).
  [[nodiscard]] bool stopped() const { return stopped_; }
  // True once a line with content was returned.
  [[nodiscard]] bool seen_content() const { return seen_content_; }

  [[nodiscard]] int last_line() const { return line_; }
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] Diagnostics& diagnostics() { return diag_; }
  void error(int line, std::string message) { diag_.add(name_, line, std::move(message)); }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

  // A plain character loop: string_view::find_first_of costs a memchr per character.
  void split(Record& r) {
    r.fields.clear();
    const char* p = buffer_.data();
    const char* end = p + buffer_.size();
    if (const void* hash = std::memchr(p, '#', buffer_.size())) end = static_cast<const char*>(hash);
    while (p < end) {
      while (p < end && is_space(*p)) ++p;
      const char* start = p;
      while (p < end && !is_space(*p)) ++p;
      if (p > start) r.fields.emplace_back(start, static_cast<std::size_t>(p - start));
    }
  }

  // One line into buffer_ (without its newline), never more than kMaxLineBytes + 1 bytes
  // read for it: a file without newlines (/dev/zero) stops after 1 MiB, not at the end of
  // memory. istream::getline into a fixed buffer sets failbit when the line does not fit.
  // The buffer is allocated once per file and never cleared: resizing a string to 1 MiB per
  // line zero-filled it each time, which was most of the cost of reading a 100,000-vertex
  // mesh. Nor is it zeroed when allocated (make_unique_for_overwrite): getline writes what is
  // read, and only the pages a line reaches are touched. Zeroing 1 MiB per file was a fifth of
  // a small `drlab verify` (four files: 4 MiB of memset and page faults, about 5 ms).
  bool read_line() {
    if (stopped_) return false;
    if (!raw_) raw_ = std::make_unique_for_overwrite<char[]>(kRawBytes);
    in_.getline(raw_.get(), static_cast<std::streamsize>(kRawBytes));
    const auto got = static_cast<std::size_t>(in_.gcount());
    if (got == 0 && (in_.eof() || in_.fail())) {
      buffer_ = {};
      return false;
    }
    bytes_ += got;
    // The newline was extracted (and counted) unless the line ended at end of file or did
    // not fit.
    const std::size_t stored = (in_.eof() || in_.fail()) ? got : got - 1;
    if (stored > kMaxLineBytes) {
      error(line_ + 1, "line " + std::to_string(line_ + 1) + " is longer than " + std::to_string(kMaxLineBytes) +
                           " bytes, the input line limit (engine/core/io.h)");
      stopped_ = true;
      return false;
    }
    if (bytes_ > kMaxInputBytes) {
      error(line_ + 1, "the file is larger than " + std::to_string(kMaxInputBytes) +
                           " bytes, the input size limit (engine/core/io.h)");
      stopped_ = true;
      return false;
    }
    buffer_ = std::string_view(raw_.get(), stored);
    return true;
  }

  static constexpr std::size_t kRawBytes = kMaxLineBytes + 2;
  std::istream& in_;
  std::string name_;
  Diagnostics& diag_;
  std::unique_ptr<char[]> raw_;
  std::string_view buffer_;  // the current line, in raw_
  int line_ = 0;
  std::uint64_t bytes_ = 0;
  bool stopped_ = false;
  bool seen_content_ = false;
};

// ---------------------------------------------------------------------------------------
// Numbers
// ---------------------------------------------------------------------------------------

// std::from_chars rejects a leading '+', which Triangle's strtod accepts ("+1.5e3").
std::string_view strip_plus(std::string_view s) {
  if (s.size() > 1 && s[0] == '+' && s[1] != '+' && s[1] != '-') s.remove_prefix(1);
  return s;
}

enum class NumStatus { Ok, NotNumber, NotFinite, Overflow, Underflow };

// Decimal order of magnitude of a syntactically valid number that from_chars reported as
// out of range: positive means overflow, otherwise underflow. Only its sign matters.
long long decimal_order(std::string_view s) {
  long long order = 0;
  bool seen_nonzero = false, after_point = false;
  std::size_t i = 0;
  for (; i < s.size() && s[i] != 'e' && s[i] != 'E'; ++i) {
    const char c = s[i];
    if (c == '.') {
      after_point = true;
    } else if (c >= '0' && c <= '9') {
      if (!seen_nonzero && c != '0') seen_nonzero = true;
      if (seen_nonzero && !after_point) ++order;        // integer digits raise the order
      if (!seen_nonzero && after_point) --order;        // leading fractional zeros lower it
    }
  }
  if (i < s.size()) {
    long long e = 0;
    const std::string_view ex = strip_plus(s.substr(i + 1));
    std::from_chars(ex.data(), ex.data() + ex.size(), e);  // huge exponents saturate below
    if (e > 1000000 || ex.size() > 8) e = (ex.starts_with('-') ? -1000000 : 1000000);
    order += e;
  }
  return order;
}

// Exact (correctly rounded) and locale-free, unlike strtod.
NumStatus parse_double(std::string_view token, double& out) {
  const std::string_view s = strip_plus(token);
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::general);
  if (ptr != s.data() + s.size() || ec == std::errc::invalid_argument) return NumStatus::NotNumber;
  if (ec == std::errc::result_out_of_range) {
    return decimal_order(s) > 0 ? NumStatus::Overflow : NumStatus::Underflow;
  }
  if (!std::isfinite(v)) return NumStatus::NotFinite;  // literal "nan", "inf", "infinity"
  out = v;
  return NumStatus::Ok;
}

enum class IntStatus { Ok, NotInteger, OutOfRange };

IntStatus parse_int(std::string_view token, long long& out) {
  const std::string_view s = strip_plus(token);
  long long v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec == std::errc::result_out_of_range && ptr == s.data() + s.size()) return IntStatus::OutOfRange;
  if (ec != std::errc() || ptr != s.data() + s.size()) return IntStatus::NotInteger;
  out = v;
  return IntStatus::Ok;
}

// Built by appending: GCC 12 warns falsely (-Wrestrict) on "'" + std::string(s).
std::string quoted(std::string_view s) {
  std::string q;
  q.reserve(s.size() + 2);
  q.append(1, '\'').append(s).append(1, '\'');
  return q;
}

// ---------------------------------------------------------------------------------------
// Field readers that report with context ("vertex 11: y coordinate 'abc' is not a number").
// Messages are only built when there is a problem: reading stays cheap per line.
// ---------------------------------------------------------------------------------------

// An item as the file numbers it ("vertex 11"), or "header".
struct Item {
  const char* kind;
  long long number = 0;
  bool is_header = false;
  [[nodiscard]] std::string str() const { return is_header ? "header" : std::string(kind) + " " + std::to_string(number); }
};
const Item kHeader{"header", 0, true};

// "y coordinate", or "attribute 2" when ordinal > 0.
std::string field_name(const char* what, int ordinal) {
  return ordinal > 0 ? std::string(what) + " " + std::to_string(ordinal) : std::string(what);
}

// Reads a finite double; on failure reports and returns 0 (the load fails anyway).
double read_real(LineSource& src, int line, const Item& item, const char* what, std::string_view token,
                 int ordinal = 0) {
  double v = 0.0;
  const NumStatus status = parse_double(token, v);
  if (status == NumStatus::Ok) return v;
  const std::string prefix = item.str() + ": " + field_name(what, ordinal) + " " + quoted(token);
  switch (status) {
    case NumStatus::Ok: break;
    case NumStatus::NotNumber: src.error(line, prefix + " is not a number"); break;
    case NumStatus::NotFinite: src.error(line, prefix + " is not finite"); break;
    case NumStatus::Overflow: src.error(line, prefix + " is not finite (overflows double)"); break;
    case NumStatus::Underflow:
      src.error(line, prefix + " underflows double (nonzero but smaller than the least subnormal)");
      break;
  }
  return 0.0;
}

std::optional<long long> read_integer(LineSource& src, int line, const Item& item, const std::string& what,
                                      std::string_view token) {
  long long v = 0;
  switch (parse_int(token, v)) {
    case IntStatus::Ok: return v;
    case IntStatus::NotInteger: src.error(line, item.str() + ": " + what + " " + quoted(token) + " is not an integer"); break;
    case IntStatus::OutOfRange: src.error(line, item.str() + ": " + what + " " + quoted(token) + " is out of range"); break;
  }
  return std::nullopt;
}

int read_marker(LineSource& src, int line, const Item& item, std::string_view token) {
  const auto v = read_integer(src, line, item, "boundary marker", token);
  if (!v) return 0;
  if (*v < INT32_MIN || *v > INT32_MAX) {
    src.error(line, item.str() + ": boundary marker " + quoted(token) + " is out of range");
    return 0;
  }
  return static_cast<int>(*v);
}

// A header count: a non-negative integer.
std::optional<long long> read_count(LineSource& src, int line, const std::string& what, std::string_view token) {
  const auto v = read_integer(src, line, kHeader, what, token);
  if (!v) return std::nullopt;
  if (*v < 0) {
    src.error(line, "header: " + what + " " + std::to_string(*v) + " is negative");
    return std::nullopt;
  }
  return v;
}

// A 0/1 flag field in a header ("#boundary markers").
std::optional<bool> read_flag(LineSource& src, int line, const std::string& what, std::string_view token) {
  const auto v = read_integer(src, line, kHeader, what, token);
  if (!v) return std::nullopt;
  if (*v != 0 && *v != 1) {
    src.error(line, "header: " + what + " must be 0 or 1, found " + std::to_string(*v));
    return std::nullopt;
  }
  return *v == 1;
}

// `item` names the line's item ("vertex 3", "vertex header"); `layout` its expected fields.
bool expect_fields(LineSource& src, const Record& r, const std::string& item, std::size_t expected,
                   const std::string& layout) {
  if (r.fields.size() == expected) return true;
  src.error(r.line, item + ": expected " + std::to_string(expected) + " field" + (expected == 1 ? "" : "s") + " (" +
                        layout + "), found " + std::to_string(r.fields.size()));
  return false;
}

bool expect_fields(LineSource& src, const Record& r, const Item& item, std::size_t expected,
                   const std::string& layout) {
  return r.fields.size() == expected || expect_fields(src, r, item.str(), expected, layout);
}

// ---------------------------------------------------------------------------------------
// Numbering: Triangle takes 0 or 1 from the first vertex's index; every later item of
// every section must then be numbered first, first+1, ...
// ---------------------------------------------------------------------------------------

struct Numbering {
  int first = 1;
  bool known = false;
};

Item item_at(const char* kind, const Numbering& n, long long i) { return {kind, n.first + i}; }

// Checks the index field of each item of one section. The file's first item fixes the
// numbering. An index is accepted if it is the item's position (first + i) or follows the
// previous index, so a mistyped, missing or extra line is one problem rather than one per
// line that follows.
class IndexCheck {
 public:
  IndexCheck(Numbering& n, const char* kind) : n_(n), kind_(kind) {}

  void operator()(LineSource& src, const Record& r, long long i) {
    long long v = 0;
    const bool first_of_file = !n_.known;
    n_.known = true;  // a bad first index falls back to Triangle's default, 1
    if (i == 0) expected_ = n_.first;
    if (parse_int(r.fields[0], v) != IntStatus::Ok) {
      src.error(r.line, item_at(kind_, n_, i).str() + ": index " + quoted(r.fields[0]) + " is not an integer");
      ++expected_;
      return;
    }
    if (first_of_file) {
      if (v == 0 || v == 1) {
        n_.first = static_cast<int>(v);
      } else {
        src.error(r.line, std::string("first ") + kind_ + " has index " + std::to_string(v) +
                              "; numbering must start at 0 or 1");
      }
    } else if (v != n_.first + i && v != expected_) {
      src.error(r.line, item_at(kind_, n_, i).str() + ": index " + std::to_string(v) + " is out of sequence (expected " +
                            std::to_string(n_.first + i) + "; numbering starts at " + std::to_string(n_.first) +
                            " and is consecutive; or the section header's count is larger than its number of lines)");
    }
    expected_ = v + 1;
  }

 private:
  Numbering& n_;
  const char* kind_;
  long long expected_ = 0;
};

// A vertex reference (segment or triangle endpoint), converted to 0-based. `vertex_count`
// is negative when the vertices are unknown (their file could not be read).
Index read_endpoint(LineSource& src, const Record& r, const Item& item, const char* what,
                    std::string_view token, const Numbering& n, long long vertex_count) {
  const auto v = read_integer(src, r.line, item, what, token);
  if (!v) return kNoIndex;
  const long long zero_based = *v - n.first;
  if (vertex_count >= 0 && (zero_based < 0 || zero_based >= vertex_count)) {
    const std::string range = vertex_count == 0 ? "there are no vertices"
                                                : "vertices are numbered " + std::to_string(n.first) + " to " +
                                                      std::to_string(n.first + vertex_count - 1);
    src.error(r.line, item.str() + ": " + what + " " + std::to_string(*v) + " does not exist (" + range + ")");
    return kNoIndex;
  }
  if (zero_based < 0 || zero_based >= static_cast<long long>(kNoIndex)) return kNoIndex;
  return static_cast<Index>(zero_based);
}

// ---------------------------------------------------------------------------------------
// Sections
// ---------------------------------------------------------------------------------------

// The header line that opened a section, for the truncation message.
struct SectionHeader {
  int line = 0;
  long long count = 0;
};

// Reads the next record for item i of a section; false (after reporting) when the file
// ends first.
bool next_item(LineSource& src, Record& r, const SectionHeader& h, const char* plural, long long i) {
  if (src.next(r)) return true;
  if (src.stopped()) return false;
  src.error(src.last_line(), "truncated: header of line " + std::to_string(h.line) + " promises " +
                                 std::to_string(h.count) + " " + plural + ", file ends after " + std::to_string(i));
  return false;
}

// Reads a section header; false (after reporting) when the file ends first.
bool next_header(LineSource& src, Record& r, const char* section) {
  if (src.next(r)) return true;
  if (src.stopped()) return false;
  if (src.last_line() == 0 || !src.seen_content()) {
    // Nothing but blank lines and comments (or nothing at all): name it as such, on line 1.
    src.error(std::max(src.last_line(), 1), std::string("empty file: no ") + section + " header (" +
                                                std::to_string(src.last_line()) + " lines, none with content)");
    return false;
  }
  src.error(src.last_line(), std::string("truncated: file ends before the ") + section + " header");
  return false;
}

// Items are appended one line at a time; this bound (io.h) keeps memory bounded and 0-based
// indices representable in Index (it is never used to allocate).
bool too_many(LineSource& src, const Record& r, const char* plural, long long i) {
  if (i < static_cast<long long>(kMaxSectionItems)) return false;
  src.error(r.line, std::string("too many ") + plural + " (at most " + std::to_string(kMaxSectionItems) +
                        " per section, the input size limit of engine/core/io.h)");
  return true;
}

struct Vertices {
  std::vector<Point2> points;
  std::vector<int> markers;
  std::vector<double> attributes;
  std::vector<int> lines;
  int attributes_per_point = 0;
  bool has_markers = false;
  Numbering numbering;
};

struct VertexHeader {
  SectionHeader h;
  int attributes = 0;
  bool markers = false;
};

// "<#vertices> <dimension (2)> <#attributes> <#boundary markers (0 or 1)>"
std::optional<VertexHeader> read_vertex_header(LineSource& src) {
  Record r;
  if (!next_header(src, r, "vertex")) return std::nullopt;
  if (!expect_fields(src, r, "vertex header", 4, "#vertices dimension #attributes #boundary-markers")) {
    return std::nullopt;
  }
  const auto count = read_count(src, r.line, "vertex count", r.fields[0]);
  const auto dim = read_integer(src, r.line, kHeader, "dimension", r.fields[1]);
  const auto attrs = read_count(src, r.line, "attribute count", r.fields[2]);
  const auto markers = read_flag(src, r.line, "boundary marker count", r.fields[3]);
  if (dim && *dim != 2) src.error(r.line, "header: dimension is " + std::to_string(*dim) + ", must be 2");
  if (!count || !dim || *dim != 2 || !attrs || !markers) return std::nullopt;
  if (*attrs > INT32_MAX) {
    src.error(r.line, "header: attribute count " + std::to_string(*attrs) + " is absurd");
    return std::nullopt;
  }
  return VertexHeader{{r.line, *count}, static_cast<int>(*attrs), *markers};
}

// "<index> <x> <y> [attributes] [boundary marker]"; `layout` names those fields.
void parse_vertex(LineSource& src, const Record& r, long long i, Vertices& v, IndexCheck& check_index,
                  const std::string& layout) {
  check_index(src, r, i);
  const Item item = item_at("vertex", v.numbering, i);
  v.points.emplace_back();
  v.lines.push_back(r.line);
  const std::size_t nattr = static_cast<std::size_t>(v.attributes_per_point);
  const std::size_t expected = 3 + nattr + (v.has_markers ? 1 : 0);
  if (!expect_fields(src, r, item, expected, layout)) {
    // No padding of the attributes: the problem is reported, so nothing read is handed out,
    // and padding by the header's count (up to 2^31 - 1 per line) would allocate from the
    // header before the values are there (fuzz_mesh: 3.4 GB for "3 2 429497296 0").
    if (v.has_markers) v.markers.push_back(0);
    return;
  }
  v.points.back() = {read_real(src, r.line, item, "x coordinate", r.fields[1]),
                     read_real(src, r.line, item, "y coordinate", r.fields[2])};
  for (std::size_t k = 0; k < nattr; ++k) {
    v.attributes.push_back(read_real(src, r.line, item, "attribute", r.fields[3 + k], static_cast<int>(k + 1)));
  }
  if (v.has_markers) v.markers.push_back(read_marker(src, r.line, item, r.fields[3 + nattr]));
}

// Reads the items of a vertex section whose header was `vh`; false if the file ended.
bool read_vertex_items(LineSource& src, const VertexHeader& vh, Vertices& v) {
  v.attributes_per_point = vh.attributes;
  v.has_markers = vh.markers;
  IndexCheck check_index(v.numbering, "vertex");
  const std::string layout = std::string("index x y") + (vh.attributes ? " attributes" : "") + (vh.markers ? " marker" : "");
  Record r;
  for (long long i = 0; i < vh.h.count; ++i) {
    if (!next_item(src, r, vh.h, "vertices", i)) return false;
    if (too_many(src, r, "vertices", i)) return false;
    parse_vertex(src, r, i, v, check_index, layout);
  }
  return true;
}

// After the last section only comments and blank lines may follow.
void expect_end(LineSource& src, const char* after) {
  Record r;
  if (!src.next(r)) return;
  int extra = 1;
  const int first_line = r.line;
  while (src.next(r)) ++extra;
  src.error(first_line, std::string("unexpected content after ") + after + " (" + std::to_string(extra) +
                            " non-comment line" + (extra == 1 ? "" : "s") + ")");
}

std::optional<Vertices> read_node_stream(std::istream& in, const std::string& name, Diagnostics& diag) {
  LineSource src(in, name, diag);
  const auto vh = read_vertex_header(src);
  if (!vh) return std::nullopt;
  Vertices v;
  if (!read_vertex_items(src, *vh, v)) return std::nullopt;
  expect_end(src, "the last vertex");
  return v;
}

// Opens `path` for reading; reports and returns false when it cannot.
bool open_input(std::ifstream& in, const std::string& path, Diagnostics& diag) {
  // A FIFO or a socket is refused before the open, which would wait for a writer past any
  // time limit (issue 26: `mesh --time-limit 2`, `info`, `lfs` and the suite blocked forever).
  if (const std::string why = unreadable_input_reason(path); !why.empty() && why.rfind("cannot open", 0) != 0) {
    diag.add(path, 0, why);
    return false;
  }
  in.open(path, std::ios::binary);
  if (in) return true;
  diag.add(path, 0, std::string("cannot open file: ") + std::strerror(errno));
  return false;
}

std::optional<Vertices> read_node_file(const std::string& path, Diagnostics& diag) {
  std::ifstream in;
  if (!open_input(in, path, diag)) return std::nullopt;
  return read_node_stream(in, path, diag);
}

// ---- .poly segments, holes, regions ---------------------------------------------------

struct PolyBody {
  std::vector<Segment> segments;
  std::vector<int> segment_lines;
  bool has_segment_markers = false;
  std::vector<Point2> holes;
  std::vector<int> hole_lines;
  std::vector<Region> regions;
};

// "<#segments> <#boundary markers (0 or 1)>" then "<index> <a> <b> [marker]". Also the
// .edge format, which has the same layout.
bool read_segment_section(LineSource& src, const char* kind, const char* plural, Numbering& n,
                          long long vertex_count, std::vector<Segment>& out, std::vector<int>* lines,
                          bool& has_markers) {
  Record r;
  if (!next_header(src, r, kind)) return false;
  const std::string what = std::string(kind) + " header";
  // A header with the wrong shape is most often a line of the previous section that its
  // header's count did not announce: say so, since that is the mistake to fix.
  if (!expect_fields(src, r, what, 2,
                     std::string("#") + plural + " #boundary-markers; if this line belongs to the previous section, " +
                         "that section's header count is smaller than its number of lines")) {
    return false;
  }
  const auto count = read_count(src, r.line, std::string(kind) + " count", r.fields[0]);
  const auto markers = read_flag(src, r.line, "boundary marker count", r.fields[1]);
  if (!count || !markers) return false;
  has_markers = *markers;
  const SectionHeader h{r.line, *count};
  IndexCheck check_index(n, kind);
  const std::size_t expected = has_markers ? 4 : 3;
  const std::string layout = has_markers ? "index a b marker" : "index a b";
  for (long long i = 0; i < h.count; ++i) {
    if (!next_item(src, r, h, plural, i)) return false;
    if (too_many(src, r, plural, i)) return false;
    check_index(src, r, i);
    const Item item = item_at(kind, n, i);
    Segment s;
    if (lines) lines->push_back(r.line);
    if (expect_fields(src, r, item, expected, layout)) {
      s.a = read_endpoint(src, r, item, "endpoint", r.fields[1], n, vertex_count);
      s.b = read_endpoint(src, r, item, "endpoint", r.fields[2], n, vertex_count);
      if (has_markers) s.marker = read_marker(src, r.line, item, r.fields[3]);
    }
    out.push_back(s);
  }
  return true;
}

// "<#holes>" then "<index> <x> <y>".
bool read_hole_section(LineSource& src, Numbering& n, PolyBody& body) {
  Record r;
  if (!next_header(src, r, "holes")) return false;
  if (!expect_fields(src, r, "holes header", 1, "#holes")) return false;
  const auto count = read_count(src, r.line, "hole count", r.fields[0]);
  if (!count) return false;
  const SectionHeader h{r.line, *count};
  IndexCheck check_index(n, "hole");
  for (long long i = 0; i < h.count; ++i) {
    if (!next_item(src, r, h, "holes", i)) return false;
    if (too_many(src, r, "holes", i)) return false;
    check_index(src, r, i);
    const Item item = item_at("hole", n, i);
    Point2 p;
    if (expect_fields(src, r, item, 3, "index x y")) {
      p = {read_real(src, r.line, item, "x coordinate", r.fields[1]),
           read_real(src, r.line, item, "y coordinate", r.fields[2])};
    }
    body.holes.push_back(p);
    body.hole_lines.push_back(r.line);
  }
  return true;
}

// Optional "<#regions>" then "<index> <x> <y> <attribute> <maximum area>". As triangle.c
// does, a line without the last field uses its attribute value as the area bound too.
bool read_region_section(LineSource& src, Numbering& n, PolyBody& body) {
  Record r;
  if (!src.next(r)) return true;  // the section is optional
  if (!expect_fields(src, r, "regional attributes header", 1, "#regions")) return false;
  const auto count = read_count(src, r.line, "region count", r.fields[0]);
  if (!count) return false;
  const SectionHeader h{r.line, *count};
  IndexCheck check_index(n, "region");
  for (long long i = 0; i < h.count; ++i) {
    if (!next_item(src, r, h, "regions", i)) return false;
    if (too_many(src, r, "regions", i)) return false;
    check_index(src, r, i);
    const Item item = item_at("region", n, i);
    Region g;
    if (r.fields.size() != 4 && !expect_fields(src, r, item, 5, "index x y attribute max-area")) {
      body.regions.push_back(g);
      continue;
    }
    g.seed = {read_real(src, r.line, item, "x coordinate", r.fields[1]),
              read_real(src, r.line, item, "y coordinate", r.fields[2])};
    g.attribute = read_real(src, r.line, item, "attribute", r.fields[3]);
    g.max_area = r.fields.size() == 5 ? read_real(src, r.line, item, "maximum area", r.fields[4]) : g.attribute;
    body.regions.push_back(g);
  }
  return true;
}

// Where the vertices of a .poly come from when its vertex section is empty.
struct ExternalVertices {
  const Vertices* vertices = nullptr;  // already read (read_mesh); null: read STEM.node
  std::string node_path;               // the .node beside the .poly
};

struct PolyResult {
  Vertices vertices;
  bool vertices_from_node = false;
  PolyBody body;
};

// Parses a whole .poly. Returns nothing only when the structure broke down early; the
// diagnostics say why. A partially parsed result is never handed out (callers check diag).
PolyResult parse_poly_stream(std::istream& in, const std::string& name, Diagnostics& diag,
                             const ExternalVertices& ext) {
  LineSource src(in, name, diag);
  PolyResult res;
  const auto vh = read_vertex_header(src);
  if (!vh) return res;
  long long vertex_count = vh->h.count;
  if (vh->h.count > 0) {
    if (ext.vertices) {
      src.error(vh->h.line, "the .poly lists its own vertices; a mesh's .poly must have an empty vertex section "
                            "(0 vertices), referring to " + ext.node_path);
    }
    if (!read_vertex_items(src, *vh, res.vertices)) return res;
  } else {
    // Triangle's rule: an empty vertex section means the vertices are in the .node file.
    res.vertices_from_node = true;
    vertex_count = -1;  // unknown unless the .node is read below
    if (ext.vertices) {
      vertex_count = static_cast<long long>(ext.vertices->points.size());
      res.vertices.numbering = ext.vertices->numbering;
    } else if (const std::string why = unreadable_input_reason(ext.node_path);
               !why.empty() && why.rfind("cannot open", 0) != 0) {
      // Refused before the open, as open_input refuses (issue 26: a FIFO there blocked every
      // command that reads a .poly).
      src.error(vh->h.line, "the vertex section is empty, so the vertices come from " + ext.node_path + ": " + why);
    } else if (std::ifstream node_in(ext.node_path, std::ios::binary); !node_in) {
      src.error(vh->h.line, "the vertex section is empty, so the vertices come from " + ext.node_path +
                                ", which cannot be opened: " + std::strerror(errno));
    } else if (std::optional<Vertices> node = read_node_stream(node_in, ext.node_path, diag)) {
      vertex_count = static_cast<long long>(node->points.size());
      res.vertices = std::move(*node);
    }
  }
  Numbering& n = res.vertices.numbering;
  PolyBody& body = res.body;
  if (!read_segment_section(src, "segment", "segments", n, vertex_count, body.segments, &body.segment_lines,
                            body.has_segment_markers)) {
    return res;
  }
  if (!read_hole_section(src, n, body)) return res;
  if (!read_region_section(src, n, body)) return res;
  expect_end(src, "the last section");
  return res;
}

std::string node_beside(const std::string& path) {
  return std::filesystem::path(path).replace_extension(".node").string();
}

Pslg to_pslg(PolyResult&& res) {
  Pslg g;
  Vertices& v = res.vertices;
  g.points = std::move(v.points);
  g.point_markers = std::move(v.markers);
  g.attributes_per_point = v.attributes_per_point;
  g.point_attributes = std::move(v.attributes);
  g.first_index = v.numbering.first;
  g.segments = std::move(res.body.segments);
  g.has_segment_markers = res.body.has_segment_markers;
  g.holes = std::move(res.body.holes);
  g.regions = std::move(res.body.regions);
  // Items were appended as read (nothing is reserved from a header count), so each vector
  // holds up to twice its items; the PSLG lives as long as the run that meshes it (the output
  // carries its labels, domain.poly is written from it), and the slack was 430 KB of the 50k
  // coastline's peak (docs/performance.md). One copy each, while little else is allocated.
  g.points.shrink_to_fit();
  g.point_markers.shrink_to_fit();
  g.point_attributes.shrink_to_fit();
  g.segments.shrink_to_fit();
  return g;
}

void fill_source_map(SourceMap* where, const std::string& name, const PolyResult& res) {
  if (!where) return;
  where->file = name;
  // Vertices read from the .node beside the .poly have their lines in that file.
  where->point_file = res.vertices_from_node ? node_beside(name) : std::string();
  where->point_lines = res.vertices.lines;
  where->segment_lines = res.body.segment_lines;
  where->hole_lines = res.body.hole_lines;
}

// ---- .ele ----------------------------------------------------------------------------

struct Triangles {
  std::vector<TriMesh::Triangle> triangles;
  std::vector<double> attributes;
  int attributes_per_triangle = 0;
};

// "<#triangles> <nodes per triangle (3 or 6)> <#attributes>" then
// "<index> <v1> <v2> <v3> [3 more nodes] [attributes]". Of a 6-node (quadratic) triangle
// only the three corners, which come first, are kept.
std::optional<Triangles> read_ele_stream(std::istream& in, const std::string& name, Diagnostics& diag, Numbering n,
                                         long long vertex_count) {
  LineSource src(in, name, diag);
  Record r;
  if (!next_header(src, r, "triangle")) return std::nullopt;
  if (!expect_fields(src, r, "triangle header", 3, "#triangles nodes-per-triangle #attributes")) return std::nullopt;
  const auto count = read_count(src, r.line, "triangle count", r.fields[0]);
  const auto nodes = read_integer(src, r.line, kHeader, "nodes per triangle", r.fields[1]);
  const auto attrs = read_count(src, r.line, "attribute count", r.fields[2]);
  if (nodes && *nodes != 3 && *nodes != 6) {
    src.error(r.line, "header: nodes per triangle is " + std::to_string(*nodes) + ", must be 3 or 6");
  }
  if (!count || !nodes || (*nodes != 3 && *nodes != 6) || !attrs) return std::nullopt;
  if (*attrs > INT32_MAX) {
    src.error(r.line, "header: attribute count " + std::to_string(*attrs) + " is absurd");
    return std::nullopt;
  }
  Triangles t;
  t.attributes_per_triangle = static_cast<int>(*attrs);
  const SectionHeader h{r.line, *count};
  const std::size_t nattr = static_cast<std::size_t>(*attrs);
  const std::size_t expected = 1 + static_cast<std::size_t>(*nodes) + nattr;
  const std::string layout = std::string("index ") + (*nodes == 3 ? "v1 v2 v3" : "v1 ... v6") +
                             (nattr ? " attributes" : "");
  IndexCheck check_index(n, "triangle");
  for (long long i = 0; i < h.count; ++i) {
    if (!next_item(src, r, h, "triangles", i)) return std::nullopt;
    if (too_many(src, r, "triangles", i)) return std::nullopt;
    check_index(src, r, i);
    const Item item = item_at("triangle", n, i);
    TriMesh::Triangle tri;
    if (expect_fields(src, r, item, expected, layout)) {
      for (std::size_t k = 0; k < 3; ++k) {
        tri.v[k] = read_endpoint(src, r, item, "corner", r.fields[1 + k], n, vertex_count);
      }
      for (std::size_t k = 3; k < static_cast<std::size_t>(*nodes); ++k) {
        read_endpoint(src, r, item, "node", r.fields[1 + k], n, vertex_count);  // checked, then dropped
      }
      for (std::size_t k = 0; k < nattr; ++k) {
        t.attributes.push_back(read_real(src, r.line, item, "attribute", r.fields[1 + static_cast<std::size_t>(*nodes) + k],
                                         static_cast<int>(k + 1)));
      }
    }  // else reported: no padding of the attributes, as for a vertex (parse_vertex)
    t.triangles.push_back(tri);
  }
  expect_end(src, "the last triangle");
  return t;
}

// ---------------------------------------------------------------------------------------
// Writing
// ---------------------------------------------------------------------------------------

// Buffers lines and hands them to the stream in large chunks.
class TextWriter {
 public:
  explicit TextWriter(std::ostream& out) : out_(out) {}
  ~TextWriter() { flush(); }
  TextWriter(const TextWriter&) = delete;
  TextWriter& operator=(const TextWriter&) = delete;

  TextWriter& word(std::string_view s) {
    if (!at_line_start_) buf_ += ' ';
    buf_ += s;
    at_line_start_ = false;
    return *this;
  }
  TextWriter& integer(long long v) {
    char buf[24];
    return word(std::string_view(buf, static_cast<std::size_t>(std::to_chars(buf, buf + sizeof buf, v).ptr - buf)));
  }
  // format_double's text without a string per number (the .node writer's 2 per vertex were
  // most of its allocations).
  TextWriter& real(double v) {
    if (v == 0) v = 0.0;  // as format_double
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
    return word(std::string_view(buf, static_cast<std::size_t>(res.ptr - buf)));
  }
  void end_line() {
    buf_ += '\n';
    at_line_start_ = true;
    if (buf_.size() > (1u << 16)) flush();
  }
  void comment(const std::string& text) {
    if (text.empty()) return;
    std::string_view rest(text);
    if (rest.ends_with('\n')) rest.remove_suffix(1);
    for (;;) {
      const auto nl = rest.find('\n');
      const std::string_view line = rest.substr(0, nl);
      buf_ += line.empty() ? "#" : "# ";
      buf_ += line;
      buf_ += '\n';
      if (nl == std::string_view::npos) break;
      rest.remove_prefix(nl + 1);
    }
  }
  void flush() {
    out_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
    buf_.clear();
  }

 private:
  std::ostream& out_;
  std::string buf_;
  bool at_line_start_ = true;
};

// A writer must not produce a file that the readers reject, so everything is checked
// before the first byte is written (a stream is never left with half a file).
[[noreturn]] void unwritable(const char* what, const std::string& why) {
  throw std::invalid_argument(std::string(what) + ": " + why);
}

void require_finite(const char* what, const char* item, std::size_t i, double x) {
  if (!std::isfinite(x)) unwritable(what, std::string(item) + " " + std::to_string(i) + " has a non-finite number");
}

void require_first_index(const char* what, int first_index) {
  if (first_index != 0 && first_index != 1) unwritable(what, "first_index must be 0 or 1, is " + std::to_string(first_index));
}

void require_vertices(const char* what, const std::vector<Point2>& points, const std::vector<int>& markers,
                      int attrs_per_point, const std::vector<double>& attrs) {
  if (!markers.empty() && markers.size() != points.size()) unwritable(what, "point_markers must be empty or one per point");
  if (attrs_per_point < 0 || attrs.size() != points.size() * static_cast<std::size_t>(attrs_per_point)) {
    unwritable(what, "point_attributes must hold attributes_per_point values per point");
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    require_finite(what, "vertex", i, points[i].x);
    require_finite(what, "vertex", i, points[i].y);
  }
  for (std::size_t k = 0; k < attrs.size(); ++k) {
    require_finite(what, "vertex", k / static_cast<std::size_t>(attrs_per_point), attrs[k]);
  }
}

// Segment endpoints must name existing vertices, or the file would not read back.
void require_segments(const char* what, const std::vector<Segment>& segments, std::size_t npoints) {
  for (std::size_t i = 0; i < segments.size(); ++i) {
    if (segments[i].a >= npoints || segments[i].b >= npoints) {
      unwritable(what, "segment " + std::to_string(i) + " has an endpoint that is not a vertex");
    }
  }
}

void require_pslg(const Pslg& g) {
  require_first_index("write_poly", g.first_index);
  require_vertices("write_poly", g.points, g.point_markers, g.attributes_per_point, g.point_attributes);
  require_segments("write_poly", g.segments, g.points.size());
  for (std::size_t i = 0; i < g.holes.size(); ++i) {
    require_finite("write_poly", "hole", i, g.holes[i].x);
    require_finite("write_poly", "hole", i, g.holes[i].y);
  }
  for (std::size_t i = 0; i < g.regions.size(); ++i) {
    const Region& r = g.regions[i];
    for (double x : {r.seed.x, r.seed.y, r.attribute, r.max_area}) require_finite("write_poly", "region", i, x);
  }
}

void require_mesh(const char* what, const TriMesh& m) {
  require_first_index(what, m.first_index);
  require_vertices(what, m.points, m.point_markers, m.attributes_per_point, m.point_attributes);
  require_segments(what, m.segments, m.points.size());
  if (m.attributes_per_triangle < 0 ||
      m.triangle_attributes.size() != m.triangles.size() * static_cast<std::size_t>(m.attributes_per_triangle)) {
    unwritable(what, "triangle_attributes must hold attributes_per_triangle values per triangle");
  }
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    for (Index v : m.triangles[i].v) {
      if (v >= m.points.size()) unwritable(what, "triangle " + std::to_string(i) + " has a corner that is not a vertex");
    }
  }
  for (std::size_t k = 0; k < m.triangle_attributes.size(); ++k) {
    require_finite(what, "triangle", k / static_cast<std::size_t>(m.attributes_per_triangle), m.triangle_attributes[k]);
  }
}

void write_vertex_section(TextWriter& w, int first, const std::vector<Point2>& points, const std::vector<int>& markers,
                          int attrs_per_point, const std::vector<double>& attrs) {
  const std::size_t nattr = static_cast<std::size_t>(attrs_per_point);
  w.integer(static_cast<long long>(points.size())).integer(2).integer(attrs_per_point).integer(markers.empty() ? 0 : 1);
  w.end_line();
  for (std::size_t i = 0; i < points.size(); ++i) {
    w.integer(first + static_cast<long long>(i)).real(points[i].x).real(points[i].y);
    for (std::size_t k = 0; k < nattr; ++k) w.real(attrs[i * nattr + k]);
    if (!markers.empty()) w.integer(markers[i]);
    w.end_line();
  }
}

void write_segment_section(TextWriter& w, int first, const std::vector<Segment>& segments, bool markers) {
  w.integer(static_cast<long long>(segments.size())).integer(markers ? 1 : 0);
  w.end_line();
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const Segment& s = segments[i];
    w.integer(first + static_cast<long long>(i)).integer(first + static_cast<long long>(s.a));
    w.integer(first + static_cast<long long>(s.b));
    if (markers) w.integer(s.marker);
    w.end_line();
  }
}

// The whole .poly text of an already checked Pslg.
void write_poly_text(std::ostream& out, const Pslg& g, const std::string& header_comment) {
  TextWriter w(out);
  w.comment(header_comment);
  write_vertex_section(w, g.first_index, g.points, g.point_markers, g.attributes_per_point, g.point_attributes);
  write_segment_section(w, g.first_index, g.segments, g.has_segment_markers);
  w.integer(static_cast<long long>(g.holes.size()));
  w.end_line();
  for (std::size_t i = 0; i < g.holes.size(); ++i) {
    w.integer(g.first_index + static_cast<long long>(i)).real(g.holes[i].x).real(g.holes[i].y);
    w.end_line();
  }
  if (g.regions.empty()) return;  // the section is optional; Triangle omits it when empty
  w.integer(static_cast<long long>(g.regions.size()));
  w.end_line();
  for (std::size_t i = 0; i < g.regions.size(); ++i) {
    const Region& r = g.regions[i];
    w.integer(g.first_index + static_cast<long long>(i)).real(r.seed.x).real(r.seed.y).real(r.attribute);
    w.real(r.max_area);
    w.end_line();
  }
}

// Every writer goes through AtomicFile (atomic_file.h): PATH is either the old file or the
// complete new one, never a torn write, and a failure leaves no temporary behind.
template <class Body>
void write_atomically(const std::string& path, Body&& body) {
  AtomicFile file(path);
  body(file.stream());
  file.commit();
}

std::optional<Triangles> read_ele_file(const std::string& path, Diagnostics& diag, Numbering n, long long nverts) {
  std::ifstream in;
  if (!open_input(in, path, diag)) return std::nullopt;
  return read_ele_stream(in, path, diag, n, nverts);
}

TriMesh to_mesh(Vertices&& v) {
  TriMesh m;
  m.points = std::move(v.points);
  m.point_markers = std::move(v.markers);
  m.attributes_per_point = v.attributes_per_point;
  m.point_attributes = std::move(v.attributes);
  m.first_index = v.numbering.first;
  return m;
}

// Reads a mesh's output segments from PREFIX.poly (empty vertex section) or PREFIX.edge.
void read_mesh_segments(const std::string& prefix, const Vertices& v, Diagnostics& diag, TriMesh& m) {
  const std::string poly = prefix + ".poly", edge = prefix + ".edge";
  std::error_code ec;
  if (std::filesystem::exists(poly, ec)) {
    std::ifstream in;
    if (!open_input(in, poly, diag)) return;
    PolyResult res = parse_poly_stream(in, poly, diag, {&v, prefix + ".node"});
    m.segments = std::move(res.body.segments);
    m.has_segment_markers = res.body.has_segment_markers;
  } else if (std::filesystem::exists(edge, ec)) {
    std::ifstream in;
    if (!open_input(in, edge, diag)) return;
    LineSource src(in, edge, diag);
    Numbering n = v.numbering;
    if (read_segment_section(src, "edge", "edges", n, static_cast<long long>(v.points.size()), m.segments, nullptr,
                             m.has_segment_markers)) {
      expect_end(src, "the last edge");
    }
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Public API
// ---------------------------------------------------------------------------------------

std::string format_double(double v) {
  if (v == 0) v = 0.0;  // -0 is written 0, as Triangle writes it (the same point)
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
  return std::string(buf, res.ptr);
}

Pslg parse_poly(std::istream& in, const std::string& name, SourceMap* where) {
  Diagnostics diag;
  PolyResult res = parse_poly_stream(in, name, diag, {nullptr, node_beside(name)});
  if (!diag.empty()) throw InputError(std::move(diag));
  fill_source_map(where, name, res);
  return to_pslg(std::move(res));
}

Pslg read_poly(const std::string& path, SourceMap* where) {
  std::ifstream in;
  if (Diagnostics diag; !open_input(in, path, diag)) throw InputError(std::move(diag));
  return parse_poly(in, path, where);
}

Pslg parse_node(std::istream& in, const std::string& name, SourceMap* where) {
  Diagnostics diag;
  std::optional<Vertices> v = read_node_stream(in, name, diag);
  if (!diag.empty() || !v) throw InputError(std::move(diag));
  PolyResult res;
  res.vertices = std::move(*v);
  fill_source_map(where, name, res);
  return to_pslg(std::move(res));
}

Pslg read_node(const std::string& path, SourceMap* where) {
  std::ifstream in;
  if (Diagnostics diag; !open_input(in, path, diag)) throw InputError(std::move(diag));
  return parse_node(in, path, where);
}

TriMesh read_node_ele(const std::string& node_path, const std::string& ele_path) {
  Diagnostics diag;
  std::optional<Vertices> v = read_node_file(node_path, diag);
  // Without usable vertices the .ele is still checked for its own problems.
  const Numbering n = v ? v->numbering : Numbering{};
  const long long nverts = v ? static_cast<long long>(v->points.size()) : -1;
  std::optional<Triangles> t = read_ele_file(ele_path, diag, n, nverts);
  if (!diag.empty() || !v || !t) throw InputError(std::move(diag));
  TriMesh m = to_mesh(std::move(*v));
  m.triangles = std::move(t->triangles);
  m.attributes_per_triangle = t->attributes_per_triangle;
  m.triangle_attributes = std::move(t->attributes);
  return m;
}

TriMesh read_mesh(const std::string& prefix) {
  Diagnostics diag;
  std::optional<Vertices> v = read_node_file(prefix + ".node", diag);
  const Numbering n = v ? v->numbering : Numbering{};
  const long long nverts = v ? static_cast<long long>(v->points.size()) : -1;
  std::optional<Triangles> t = read_ele_file(prefix + ".ele", diag, n, nverts);
  TriMesh m;
  if (v) read_mesh_segments(prefix, *v, diag, m);
  if (!diag.empty() || !v || !t) throw InputError(std::move(diag));
  std::vector<Segment> segments = std::move(m.segments);
  const bool seg_markers = m.has_segment_markers;
  m = to_mesh(std::move(*v));
  m.triangles = std::move(t->triangles);
  m.attributes_per_triangle = t->attributes_per_triangle;
  m.triangle_attributes = std::move(t->attributes);
  m.segments = std::move(segments);
  m.has_segment_markers = seg_markers;
  return m;
}

void write_poly(std::ostream& out, const Pslg& g, const std::string& header_comment) {
  require_pslg(g);
  write_poly_text(out, g, header_comment);
  if (!out) throw std::runtime_error("write_poly: I/O error on the output stream");
}

void write_poly(const std::string& path, const Pslg& g, const std::string& header_comment) {
  require_pslg(g);
  write_atomically(path, [&](std::ostream& out) { write_poly_text(out, g, header_comment); });
}

void write_node(const std::string& path, const TriMesh& m, const std::string& header_comment) {
  require_mesh("write_node", m);
  write_atomically(path, [&](std::ostream& out) {
    TextWriter w(out);
    w.comment(header_comment);
    write_vertex_section(w, m.first_index, m.points, m.point_markers, m.attributes_per_point, m.point_attributes);
  });
}

void write_ele(const std::string& path, const TriMesh& m, const std::string& header_comment) {
  require_mesh("write_ele", m);
  const std::size_t nattr = static_cast<std::size_t>(m.attributes_per_triangle);
  write_atomically(path, [&](std::ostream& out) {
    TextWriter w(out);
    w.comment(header_comment);
    w.integer(static_cast<long long>(m.triangles.size())).integer(3).integer(m.attributes_per_triangle);
    w.end_line();
    for (std::size_t i = 0; i < m.triangles.size(); ++i) {
      w.integer(m.first_index + static_cast<long long>(i));
      for (Index v : m.triangles[i].v) w.integer(m.first_index + static_cast<long long>(v));
      for (std::size_t k = 0; k < nattr; ++k) w.real(m.triangle_attributes[i * nattr + k]);
      w.end_line();
    }
  });
}

void write_edge(const std::string& path, const TriMesh& m, const std::string& header_comment) {
  require_mesh("write_edge", m);
  write_atomically(path, [&](std::ostream& out) {
    TextWriter w(out);
    w.comment(header_comment);
    write_segment_section(w, m.first_index, m.segments, m.has_segment_markers);
  });
}

void write_mesh_poly(const std::string& path, const TriMesh& m, const std::string& header_comment) {
  require_mesh("write_mesh_poly", m);
  write_atomically(path, [&](std::ostream& out) {
    TextWriter w(out);
    w.comment(header_comment);
    // An empty vertex section whose header repeats the .node's layout, as Triangle's -p
    // output does; readers then take the vertices from the .node beside it.
    w.integer(0).integer(2).integer(m.attributes_per_point).integer(m.point_markers.empty() ? 0 : 1);
    w.end_line();
    write_segment_section(w, m.first_index, m.segments, m.has_segment_markers);
    w.integer(0);  // no holes
    w.end_line();
  });
}

void write_mesh(const std::string& prefix, const TriMesh& m, const std::string& header_comment) {
  write_node(prefix + ".node", m, header_comment);
  write_ele(prefix + ".ele", m, header_comment);
  write_mesh_poly(prefix + ".poly", m, header_comment);
}

}  // namespace drlab
