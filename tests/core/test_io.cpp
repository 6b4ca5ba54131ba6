// Triangle-format readers and writers (engine/core/io.h): exact round trips, the shared
// example inputs, and every malformed-input case named in io.h, each asserted on its
// message and line.
#include "tests/shared_data.h"
#include "engine/core/io.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>

#include "engine/core/diagnostics.h"

namespace drlab {
namespace {

namespace fs = std::filesystem;

// ---- helpers ---------------------------------------------------------------------------

// A fresh directory per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() /
            ("drlab_test_io_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(file(name), std::ios::binary) << text;
    return file(name);
  }

 private:
  fs::path path_;
};

// Whether a writer left one of AtomicFile's temporaries (".NAME.drlab-tmp-...") in `dir`.
bool has_temporary(const std::string& dir) {
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().find(".drlab-tmp-") != std::string::npos) return true;
  }
  return false;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string shared(const std::string& name) { return std::string(DRLAB_SHARED_DATA) + "/" + name; }

// Runs `load`, which must throw InputError, and returns its diagnostics.
template <class F>
Diagnostics problems_of(F&& load) {
  try {
    load();
  } catch (const InputError& e) {
    return e.diagnostics();
  }
  ADD_FAILURE() << "expected InputError";
  return Diagnostics{};
}

// The diagnostics contain one at `line` whose message contains `text`.
::testing::AssertionResult has_problem(const Diagnostics& d, int line, const std::string& text) {
  for (const auto& item : d.items()) {
    if (item.line == line && item.message.find(text) != std::string::npos) return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "no problem at line " << line << " containing \"" << text << "\" in:\n"
                                       << d.str();
}

Pslg parse(const std::string& text, const std::string& name = "test.poly", SourceMap* where = nullptr) {
  std::istringstream in(text);
  return parse_poly(in, name, where);
}

Diagnostics parse_problems(const std::string& text, const std::string& name = "test.poly") {
  return problems_of([&] { parse(text, name); });
}

void expect_equal(const Pslg& a, const Pslg& b) {
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.point_markers, b.point_markers);
  EXPECT_EQ(a.attributes_per_point, b.attributes_per_point);
  EXPECT_EQ(a.point_attributes, b.point_attributes);
  EXPECT_EQ(a.segments, b.segments);
  EXPECT_EQ(a.has_segment_markers, b.has_segment_markers);
  EXPECT_EQ(a.holes, b.holes);
  EXPECT_EQ(a.regions, b.regions);
  EXPECT_EQ(a.first_index, b.first_index);
}

// read -> write -> read gives an equal Pslg; write -> read -> write gives identical bytes.
void expect_round_trip(const Pslg& g, const TempDir& dir) {
  const std::string comment = "written by test_io\nsecond line";
  write_poly(dir.file("a.poly"), g, comment);
  const Pslg back = read_poly(dir.file("a.poly"));
  expect_equal(g, back);
  write_poly(dir.file("b.poly"), back, comment);
  EXPECT_EQ(slurp(dir.file("a.poly")), slurp(dir.file("b.poly")));
}

// A small PSLG with everything a .poly can carry.
Pslg sample_pslg(int first_index) {
  Pslg g;
  g.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.1, 1.0 / 3.0}};
  g.point_markers = {1, 2, 3, 4, -5};
  g.attributes_per_point = 2;
  g.point_attributes = {0.5, -1e-300, 2, 3, 4, 5, 6, 7, std::nextafter(1.0, 2.0), 9};
  g.segments = {{0, 1, 7}, {1, 2, 0}, {2, 3, -2}, {3, 0, 1}};
  g.has_segment_markers = true;
  g.holes = {{0.25, 0.75}};
  g.regions = {{{0.5, 0.5}, 3.0, 0.01}, {{0.6, 0.6}, -1.0, -1.0}};
  g.first_index = first_index;
  return g;
}

// ---- well-formed input -----------------------------------------------------------------

TEST(PolyRead, ParsesEverySectionWithCommentsAndBlankLines) {
  const std::string text =
      "# a unit square\n"
      "\n"
      "4 2 1 1   # header\n"
      "1 0 0 0.5 10\n"
      "2 1 0 0.25 11   # trailing comment\n"
      "   # indented comment\n"
      "3 1 1 0.125 12\n"
      "4 0 1 0 13\n"
      "4 1\n"
      "1 1 2 5\n"
      "2 2 3 5\n"
      "3 3 4 6\n"
      "4 4 1 6\n"
      "1\n"
      "1 0.5 0.5\n"
      "2\n"
      "1 0.2 0.2 7 0.01\n"
      "2 0.3 0.3 8\n";  // four fields: Triangle uses the attribute as the area bound too
  SourceMap where;
  const Pslg g = parse(text, "square.poly", &where);
  ASSERT_EQ(g.points.size(), 4u);
  EXPECT_EQ(g.points[2], (Point2{1, 1}));
  EXPECT_EQ(g.point_markers, (std::vector<int>{10, 11, 12, 13}));
  EXPECT_EQ(g.attributes_per_point, 1);
  EXPECT_EQ(g.point_attributes, (std::vector<double>{0.5, 0.25, 0.125, 0}));
  ASSERT_EQ(g.segments.size(), 4u);
  EXPECT_EQ(g.segments[3], (Segment{3, 0, 6}));  // 0-based internally
  EXPECT_TRUE(g.has_segment_markers);
  EXPECT_EQ(g.holes, (std::vector<Point2>{{0.5, 0.5}}));
  ASSERT_EQ(g.regions.size(), 2u);
  EXPECT_EQ(g.regions[0], (Region{{0.2, 0.2}, 7, 0.01}));
  EXPECT_EQ(g.regions[1], (Region{{0.3, 0.3}, 8, 8}));
  EXPECT_EQ(g.first_index, 1);
  EXPECT_EQ(where.file, "square.poly");
  EXPECT_EQ(where.point_lines, (std::vector<int>{4, 5, 7, 8}));
  EXPECT_EQ(where.segment_lines, (std::vector<int>{10, 11, 12, 13}));
  EXPECT_EQ(where.hole_lines, (std::vector<int>{15}));
}

TEST(PolyRead, ZeroBasedNumbering) {
  const Pslg g = parse("3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n3 0\n0 0 1\n1 1 2\n2 2 0\n1\n0 0.2 0.2\n");
  EXPECT_EQ(g.first_index, 0);
  EXPECT_EQ(g.segments[2], (Segment{2, 0, 0}));
  EXPECT_EQ(g.holes.size(), 1u);
}

TEST(PolyRead, OneBasedNumbering) {
  const Pslg g = parse("3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n");
  EXPECT_EQ(g.first_index, 1);
  EXPECT_EQ(g.segments[0], (Segment{0, 1, 0}));
  EXPECT_EQ(g.segments[2], (Segment{2, 0, 0}));
}

TEST(PolyRead, NumberSyntaxAccepted) {
  const Pslg g = parse(
      "4 2 0 0\n"
      "1 0.418893E+02 -.000000E+00\n"
      "2 1e-3 +2.5\n"
      "3 +1E+2 -7\n"
      "4 4.9e-324 1.\n"
      "0 0\n0\n");
  EXPECT_EQ(g.points[0].x, 41.8893);
  EXPECT_EQ(g.points[0].y, 0.0);
  EXPECT_TRUE(std::signbit(g.points[0].y));
  EXPECT_EQ(g.points[1], (Point2{0.001, 2.5}));
  EXPECT_EQ(g.points[2], (Point2{100, -7}));
  EXPECT_EQ(g.points[3].x, std::numeric_limits<double>::denorm_min());
}

TEST(PolyRead, CrLfLineEndings) {
  const Pslg g = parse("2 2 0 0\r\n1 0 0\r\n2 1 0\r\n1 0\r\n1 1 2\r\n0\r\n");
  EXPECT_EQ(g.segments.size(), 1u);
}

TEST(PolyRead, EmptyVertexSectionReadsNodeBeside) {
  TempDir dir;
  dir.write("shape.node", "# vertices live here\n3 2 0 1\n0 0 0 5\n1 4 0 6\n2 0 3 7\n");
  const std::string poly = dir.write("shape.poly", "0 2 0 0\n3 1\n0 0 1 9\n1 1 2 9\n2 2 0 9\n0\n");
  SourceMap where;
  const Pslg g = read_poly(poly, &where);
  EXPECT_EQ(g.first_index, 0);
  EXPECT_EQ(g.points, (std::vector<Point2>{{0, 0}, {4, 0}, {0, 3}}));
  EXPECT_EQ(g.point_markers, (std::vector<int>{5, 6, 7}));
  EXPECT_EQ(g.segments[1], (Segment{1, 2, 9}));
  // The vertex lines are those of the .node, which the SourceMap names (fuzz_readers: a
  // validation problem at such a vertex had no line).
  EXPECT_EQ(where.point_file, dir.file("shape.node"));
  EXPECT_EQ(where.point_lines, (std::vector<int>{3, 4, 5}));
  EXPECT_EQ(where.segment_lines, (std::vector<int>{3, 4, 5}));
}

TEST(PolyRead, EmptyVertexSectionWithoutNodeFile) {
  TempDir dir;
  const std::string poly = dir.write("lonely.poly", "0 2 0 0\n0 0\n0\n");
  const Diagnostics d = problems_of([&] { read_poly(poly); });
  EXPECT_TRUE(has_problem(d, 1, "lonely.node, which cannot be opened"));
}

TEST(NodeRead, ReadsVerticesOnly) {
  TempDir dir;
  const std::string path = dir.write("v.node", "2 2 1 0\n1 0.5 0.25 3\n2 -1 -2 4\n");
  const Pslg g = read_node(path);
  EXPECT_EQ(g.points, (std::vector<Point2>{{0.5, 0.25}, {-1, -2}}));
  EXPECT_EQ(g.point_attributes, (std::vector<double>{3, 4}));
  EXPECT_TRUE(g.segments.empty());
}

// ---- round trips ----------------------------------------------------------------------

TEST(PolyRoundTrip, SmallBuiltInputsBothNumberings) {
  TempDir dir;
  expect_round_trip(sample_pslg(1), dir);
  expect_round_trip(sample_pslg(0), dir);
  Pslg bare;  // no markers, attributes, holes or regions
  bare.points = {{-0.0, 1e-310}, {1e300, -1e300}, {0.1, 0.2}};
  bare.segments = {{0, 1}, {1, 2}};
  expect_round_trip(bare, dir);
}

TEST(PolyRoundTrip, HeaderCommentIsWrittenAsHashLines) {
  std::ostringstream out;
  write_poly(out, sample_pslg(1), "line one\n\nline three");
  EXPECT_EQ(out.str().rfind("# line one\n#\n# line three\n5 2 2 1\n1 0 0 0.5 ", 0), 0u) << out.str();
}

TEST(PolyRoundTrip, RandomDoublesAreExact) {
  std::mt19937_64 rng(12345);
  std::uniform_int_distribution<std::uint64_t> bits;
  Pslg g;
  g.first_index = 0;
  while (g.points.size() < 2000) {
    const std::uint64_t b = bits(rng);
    double x;
    std::memcpy(&x, &b, sizeof x);
    if (std::isfinite(x)) g.points.push_back({x, std::ldexp(x, -7)});
  }
  TempDir dir;
  expect_round_trip(g, dir);
}

// -0 is written 0 (io.h, format_double), as Triangle writes it: the same point, and the
// bytes of an output do not depend on the sign of a zero. It reads back as +0, equal as a
// coordinate (the fuzz target's round trip compares zeros by value; fuzz/seeds/fuzz_readers/
// negative-zero-coordinate.poly is the input that found the difference).
TEST(PolyRoundTrip, NegativeZeroIsWrittenAsZeroAndReadsBackEqual) {
  Pslg g;
  g.first_index = 1;
  g.points = {{-0.0, -1}, {2, -0.0}, {1, 1}};
  g.segments = {{0, 1}, {1, 2}, {2, 0}};
  std::ostringstream out;
  write_poly(out, g);
  EXPECT_NE(out.str().find("\n1 0 -1\n2 2 0\n"), std::string::npos) << out.str();
  EXPECT_EQ(out.str().find("-0"), std::string::npos) << out.str();
  std::istringstream in(out.str());
  const Pslg back = parse_poly(in, "negative-zero.poly");
  ASSERT_EQ(back.points.size(), 3u);
  EXPECT_EQ(back.points[0].x, 0.0);
  EXPECT_FALSE(std::signbit(back.points[0].x));
  EXPECT_FALSE(std::signbit(back.points[1].y));
  EXPECT_EQ(back.points[0].y, -1.0);
}

TEST(PolyRoundTrip, SharedInputs) {
  DRLAB_REQUIRE_SHARED_DATA();
  for (const char* name : {"superior.poly", "A.poly", "face.poly", "la.poly"}) {
    SCOPED_TRACE(name);
    TempDir dir;
    const Pslg g = read_poly(shared(name));
    expect_round_trip(g, dir);
  }
}

TEST(SharedInputs, LoadWithDocumentedCounts) {
  DRLAB_REQUIRE_SHARED_DATA();
  const Pslg superior = read_poly(shared("superior.poly"));
  EXPECT_EQ(superior.points.size(), 518u);
  EXPECT_EQ(superior.segments.size(), 518u);
  EXPECT_EQ(superior.holes.size(), 6u);
  const Pslg a = read_poly(shared("A.poly"));
  EXPECT_EQ(a.points.size(), 29u);
  EXPECT_EQ(a.attributes_per_point, 1);
  EXPECT_EQ(a.holes.size(), 1u);
  const Pslg face = read_poly(shared("face.poly"));
  EXPECT_EQ(face.points.size(), 26u);
  EXPECT_EQ(face.segments.size(), 22u);
  EXPECT_EQ(face.holes.size(), 3u);
  const Pslg la = read_poly(shared("la.poly"));
  EXPECT_EQ(la.points.size(), 141u);
  EXPECT_EQ(la.segments.size(), 148u);
  EXPECT_TRUE(la.has_point_markers());
  EXPECT_TRUE(la.has_segment_markers);
  EXPECT_EQ(la.points[1], (Point2{41.8893, -0.0}));  // "0.418893E+02  -.000000E+00"
  EXPECT_EQ(la.point_markers[1], 101);
  EXPECT_EQ(la.segments[0], (Segment{2, 3, 102}));
  EXPECT_EQ(la.regions.size(), 6u);
}

// ---- malformed input: one case per rule, asserted on message and line ------------------

TEST(PolyErrors, MessageFormatNamesFileLineAndItem) {
  std::string text = "11 2 0 0\n";
  for (int i = 1; i <= 11; ++i) text += std::to_string(i) + " " + std::to_string(i) + (i == 11 ? " abc\n" : " 0\n");
  text += "0 0\n0\n";
  try {
    parse(text, "superior.poly");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "superior.poly:12: vertex 11: y coordinate 'abc' is not a number");
  }
}

TEST(PolyErrors, NonNumericTokens) {
  const Diagnostics d = parse_problems("2 2 0 0\n1 x1 0\n2 1 0\n1 0\n1 1 two\n0\n");
  EXPECT_TRUE(has_problem(d, 2, "vertex 1: x coordinate 'x1' is not a number"));
  EXPECT_TRUE(has_problem(d, 5, "segment 1: endpoint 'two' is not an integer"));
  EXPECT_TRUE(has_problem(parse_problems("two 2 0 0\n"), 1, "vertex count 'two' is not an integer"));
  EXPECT_TRUE(has_problem(parse_problems("1 2 0 0\n1.0 0 0\n0 0\n0\n"), 2, "index '1.0' is not an integer"));
  EXPECT_TRUE(has_problem(parse_problems("1 2 0 1\n1 0 0 m\n0 0\n0\n"), 2, "boundary marker 'm' is not an integer"));
  EXPECT_TRUE(has_problem(parse_problems("1 2 0 0\n1 0x10 0\n0 0\n0\n"), 2, "'0x10' is not a number"));
  EXPECT_TRUE(has_problem(parse_problems("1 2 0 0\n1 1e 0\n0 0\n0\n"), 2, "'1e' is not a number"));
  EXPECT_TRUE(has_problem(parse_problems("1 2 0 0\n1 +-1 0\n0 0\n0\n"), 2, "'+-1' is not a number"));
}

TEST(PolyErrors, NonFiniteCoordinates) {
  const Diagnostics d = parse_problems(
      "5 2 0 0\n1 nan 0\n2 0 inf\n3 -infinity 0\n4 1e999 0\n5 0 -1e400\n0 0\n1\n1 NaN 0\n");
  EXPECT_TRUE(has_problem(d, 2, "vertex 1: x coordinate 'nan' is not finite"));
  EXPECT_TRUE(has_problem(d, 3, "vertex 2: y coordinate 'inf' is not finite"));
  EXPECT_TRUE(has_problem(d, 4, "vertex 3: x coordinate '-infinity' is not finite"));
  EXPECT_TRUE(has_problem(d, 5, "vertex 4: x coordinate '1e999' is not finite (overflows double)"));
  EXPECT_TRUE(has_problem(d, 6, "vertex 5: y coordinate '-1e400' is not finite (overflows double)"));
  EXPECT_TRUE(has_problem(d, 9, "hole 1: x coordinate 'NaN' is not finite"));
  EXPECT_EQ(d.items().size(), 6u) << d.str();
}

TEST(PolyErrors, UnderflowIsReported) {
  EXPECT_TRUE(has_problem(parse_problems("1 2 0 0\n1 1e-400 0\n0 0\n0\n"), 2, "'1e-400' underflows double"));
  EXPECT_TRUE(has_problem(parse_problems("1 2 0 0\n1 0.00001e-320 0\n0 0\n0\n"), 2, "underflows double"));
}

TEST(PolyErrors, TruncatedVertexSection) {
  const Diagnostics d = parse_problems("# header next\n5 2 0 0\n1 0 0\n2 1 0\n\n3 1 1\n");
  EXPECT_TRUE(has_problem(d, 6, "truncated: header of line 2 promises 5 vertices, file ends after 3"));
  EXPECT_EQ(d.items().size(), 1u) << d.str();
}

TEST(PolyErrors, TruncatedLaterSections) {
  EXPECT_TRUE(has_problem(parse_problems("2 2 0 0\n1 0 0\n2 1 0\n3 0\n1 1 2\n"), 5,
                          "truncated: header of line 4 promises 3 segments, file ends after 1"));
  EXPECT_TRUE(has_problem(parse_problems("2 2 0 0\n1 0 0\n2 1 0\n1 0\n1 1 2\n"), 5,
                          "truncated: file ends before the holes header"));
  EXPECT_TRUE(has_problem(parse_problems("2 2 0 0\n1 0 0\n2 1 0\n"), 3, "file ends before the segment header"));
  EXPECT_TRUE(has_problem(parse_problems("2 2 0 0\n1 0 0\n2 1 0\n0 0\n2\n1 0.5 0.5\n"), 6,
                          "truncated: header of line 5 promises 2 holes, file ends after 1"));
}

// An empty file (or one of comments and blank lines) is named as such, on line 1, so the
// message reads "file:1: empty file ..." like every other input problem.
TEST(PolyErrors, EmptyFileHasALineNumberAndSaysEmptyFile) {
  EXPECT_TRUE(has_problem(parse_problems(""), 1, "empty file: no vertex header"));
  EXPECT_TRUE(has_problem(parse_problems("# only a comment\n\n"), 2, "empty file: no vertex header"));
}

// The input limits of io.h: a line longer than kMaxLineBytes (a file without newlines,
// /dev/zero) stops the reader at once with a message naming the limit.
TEST(PolyErrors, OverlongLineStopsAtTheLineLimit) {
  const std::string zeros(kMaxLineBytes + 10, '\0');
  const Diagnostics d = parse_problems(zeros);
  EXPECT_TRUE(has_problem(d, 1, "is longer than 1048576 bytes, the input line limit")) << d.str();
  EXPECT_EQ(d.items().size(), 1u) << d.str();
  const std::string digits = "1 2 0 0\n1 0 " + std::string(kMaxLineBytes, '0') + "\n";
  EXPECT_TRUE(has_problem(parse_problems(digits), 2, "the input line limit"));
}

TEST(PolyErrors, ContentAfterTheLastSection) {
  const Diagnostics d = parse_problems("2 2 0 0\n1 0 0\n2 1 0\n0 0\n0\n1\n1 3 3 1 -1\n# fine\n7 7\n8 8\n");
  EXPECT_TRUE(has_problem(d, 9, "unexpected content after the last section (2 non-comment lines)"));
  TempDir dir;
  const std::string node = dir.write("x.node", "1 2 0 0\n1 0 0\n1 0 0\n");
  EXPECT_TRUE(has_problem(problems_of([&] { read_node(node); }), 3, "unexpected content after the last vertex"));
}

// fuzz_mesh (out of memory): a line with too few fields was padded with the header's
// attribute count, 3.4 GB for "3 2 429497296 0"; it is a problem and allocates nothing.
TEST(PolyErrors, AnAbsurdAttributeCountOnShortLinesAllocatesNothing) {
  const Diagnostics d = parse_problems("3 2 2000000000 0\n1 0 0\n2 1 0\n3 1 1\n0 0\n0\n");
  EXPECT_TRUE(has_problem(d, 2, "vertex 1: expected 2000000003 fields (index x y attributes), found 3"));
  EXPECT_TRUE(has_problem(d, 4, "vertex 3: expected 2000000003 fields"));
  TempDir dir;
  dir.write("m.node", "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n");
  dir.write("m.ele", "2 3 2000000000\n1 1 2 3\n2 1 2 3\n");
  const Diagnostics e = problems_of([&] { read_mesh(dir.file("m")); });
  EXPECT_TRUE(has_problem(e, 2, "expected 2000000004 fields")) << e.str();
  EXPECT_TRUE(has_problem(e, 3, "expected 2000000004 fields")) << e.str();
}

TEST(PolyErrors, AbsurdCountFailsAtEndOfFileWithoutAllocating) {
  // Reserving from the header would throw std::length_error or std::bad_alloc (10^12
  // points are 16 TB), which is not InputError and would fail this test.
  const Diagnostics d = parse_problems("1000000000000 2 0 0\n1 0 0\n2 1 0\n3 1 1\n");
  EXPECT_TRUE(has_problem(d, 4, "truncated: header of line 1 promises 1000000000000 vertices, file ends after 3"));
  const Diagnostics s = parse_problems("3 2 0 0\n1 0 0\n2 1 0\n3 1 1\n1000000000000 0\n");
  EXPECT_TRUE(has_problem(s, 5, "promises 1000000000000 segments, file ends after 0"));
  EXPECT_TRUE(has_problem(parse_problems("99999999999999999999999 2 0 0\n"), 1, "is out of range"));
}

TEST(PolyErrors, NegativeCounts) {
  EXPECT_TRUE(has_problem(parse_problems("-3 2 0 0\n"), 1, "header: vertex count -3 is negative"));
  EXPECT_TRUE(has_problem(parse_problems("1 2 -1 0\n1 0 0\n0 0\n0\n"), 1, "attribute count -1 is negative"));
  EXPECT_TRUE(has_problem(parse_problems("1 2 0 0\n1 0 0\n-2 0\n0\n"), 3, "segment count -2 is negative"));
  EXPECT_TRUE(has_problem(parse_problems("1 2 0 0\n1 0 0\n0 0\n-1\n"), 4, "hole count -1 is negative"));
  EXPECT_TRUE(has_problem(parse_problems("1 2 0 0\n1 0 0\n0 0\n0\n-4\n"), 5, "region count -4 is negative"));
}

TEST(PolyErrors, DimensionMustBeTwo) {
  EXPECT_TRUE(has_problem(parse_problems("3 3 0 0\n1 0 0 0\n"), 1, "header: dimension is 3, must be 2"));
}

TEST(PolyErrors, MarkerFlagsMustBeZeroOrOne) {
  EXPECT_TRUE(has_problem(parse_problems("1 2 0 2\n"), 1, "boundary marker count must be 0 or 1, found 2"));
  EXPECT_TRUE(has_problem(parse_problems("1 2 0 0\n1 0 0\n0 5\n"), 3, "boundary marker count must be 0 or 1, found 5"));
}

TEST(PolyErrors, EndpointThatDoesNotExist) {
  const Diagnostics d = parse_problems("3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n2 0\n1 1 4\n2 0 3\n0\n");
  EXPECT_TRUE(has_problem(d, 6, "segment 1: endpoint 4 does not exist (vertices are numbered 1 to 3)"));
  EXPECT_TRUE(has_problem(d, 7, "segment 2: endpoint 0 does not exist (vertices are numbered 1 to 3)"));
  const Diagnostics z = parse_problems("3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n1 0\n0 2 3\n0\n");
  EXPECT_TRUE(has_problem(z, 6, "segment 0: endpoint 3 does not exist (vertices are numbered 0 to 2)"));
}

TEST(PolyErrors, WrongNumberOfFields) {
  const Diagnostics d = parse_problems(
      "3 2 1 1\n1 0 0 7\n2 1 0 0.5 1 9\n3 0 1 0.5 1\n1 1\n1 1 2\n1\n1 0.5\n1\n1 0 0 1 2 3\n");
  EXPECT_TRUE(has_problem(d, 2, "vertex 1: expected 5 fields (index x y attributes marker), found 4"));
  EXPECT_TRUE(has_problem(d, 3, "vertex 2: expected 5 fields (index x y attributes marker), found 6"));
  EXPECT_TRUE(has_problem(d, 6, "segment 1: expected 4 fields (index a b marker), found 3"));
  EXPECT_TRUE(has_problem(d, 8, "hole 1: expected 3 fields (index x y), found 2"));
  EXPECT_TRUE(has_problem(d, 10, "region 1: expected 5 fields (index x y attribute max-area), found 6"));
  EXPECT_EQ(d.items().size(), 5u) << d.str();
  EXPECT_TRUE(has_problem(parse_problems("3 2 0\n"), 1, "vertex header: expected 4 fields"));
  EXPECT_TRUE(has_problem(parse_problems("1 2 0 0\n1 0 0\n3\n"), 3, "segment header: expected 2 fields"));
}

TEST(PolyErrors, IndexNumberingMismatch) {
  const Diagnostics d = parse_problems("3 2 0 0\n1 0 0\n3 1 0\n3 0 1\n2 0\n1 1 2\n3 2 3\n1\n0 0.5 0.5\n");
  EXPECT_TRUE(has_problem(d, 3, "vertex 2: index 3 is out of sequence (expected 2"));
  EXPECT_TRUE(has_problem(d, 7, "segment 2: index 3 is out of sequence (expected 2"));
  EXPECT_TRUE(has_problem(d, 9, "hole 1: index 0 is out of sequence (expected 1"));
  EXPECT_EQ(d.items().size(), 3u) << d.str();
  // Numbering must start at 0 or 1; a bad start is one problem, not one per line.
  const Diagnostics s = parse_problems("3 2 0 0\n5 0 0\n6 1 0\n7 0 1\n0 0\n0\n");
  EXPECT_TRUE(has_problem(s, 2, "first vertex has index 5; numbering must start at 0 or 1"));
  EXPECT_EQ(s.items().size(), 1u) << s.str();
}

TEST(PolyErrors, AGapInTheNumberingIsOneProblem) {
  // Numbered 1 2 4 5: after the gap the numbers run on consecutively, so only the line
  // where the sequence broke is reported, not every line after it.
  const Diagnostics d = parse_problems("4 2 0 0\n1 0 0\n2 1 0\n4 1 1\n5 0 1\n0 0\n0\n");
  EXPECT_TRUE(has_problem(d, 4, "vertex 3: index 4 is out of sequence (expected 3"));
  EXPECT_EQ(d.items().size(), 1u) << d.str();
}

TEST(PolyErrors, ManyProblemsInOneRun) {
  const Diagnostics d = parse_problems(
      "4 2 0 0\n"
      "1 0 zero\n"      // line 2
      "2 1 0\n"
      "4 1 1\n"         // line 4: out of sequence
      "4 0 nan\n"       // line 5
      "2 0\n"
      "1 1 9\n"         // line 7
      "2 2 3 3\n"       // line 8
      "0\n"
      "junk\n");        // line 10: not a region count
  EXPECT_TRUE(has_problem(d, 2, "vertex 1: y coordinate 'zero' is not a number"));
  EXPECT_TRUE(has_problem(d, 4, "vertex 3: index 4 is out of sequence"));
  EXPECT_TRUE(has_problem(d, 5, "vertex 4: y coordinate 'nan' is not finite"));
  EXPECT_TRUE(has_problem(d, 7, "segment 1: endpoint 9 does not exist"));
  EXPECT_TRUE(has_problem(d, 8, "segment 2: expected 3 fields"));
  EXPECT_TRUE(has_problem(d, 10, "region count 'junk' is not an integer"));
  EXPECT_EQ(d.items().size(), 6u) << d.str();
}

TEST(PolyErrors, CapLimitsTheListAndCountsTheRest) {
  std::string text = "120 2 0 0\n";
  for (int i = 1; i <= 120; ++i) text += std::to_string(i) + " bad 0\n";
  text += "0 0\n0\n";
  const Diagnostics d = parse_problems(text);
  EXPECT_EQ(d.items().size(), Diagnostics::kDefaultCap);
  EXPECT_EQ(d.dropped(), 120 - Diagnostics::kDefaultCap);
  EXPECT_NE(d.str().find("... and 70 more problems"), std::string::npos);
}

// ---- meshes: .node, .ele, .poly / .edge ------------------------------------------------

TriMesh sample_mesh(int first_index) {
  TriMesh m;
  m.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}};
  m.point_markers = {1, 1, 1, 1, 0};
  m.attributes_per_point = 1;
  m.point_attributes = {0.1, 0.2, 0.3, 0.4, 0.5};
  m.triangles = {{{0, 1, 4}}, {{1, 2, 4}}, {{2, 3, 4}}, {{3, 0, 4}}};
  m.attributes_per_triangle = 1;
  m.triangle_attributes = {1, 2, 3, 4};
  m.segments = {{0, 1, 1}, {1, 2, 1}, {2, 3, 2}, {3, 0, 2}};
  m.has_segment_markers = true;
  m.first_index = first_index;
  return m;
}

void expect_equal(const TriMesh& a, const TriMesh& b) {
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.point_markers, b.point_markers);
  EXPECT_EQ(a.attributes_per_point, b.attributes_per_point);
  EXPECT_EQ(a.point_attributes, b.point_attributes);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.attributes_per_triangle, b.attributes_per_triangle);
  EXPECT_EQ(a.triangle_attributes, b.triangle_attributes);
  EXPECT_EQ(a.segments, b.segments);
  EXPECT_EQ(a.has_segment_markers, b.has_segment_markers);
  EXPECT_EQ(a.first_index, b.first_index);
}

TEST(MeshIo, RoundTripThroughNodeElePoly) {
  for (int first : {0, 1}) {
    TempDir dir;
    const TriMesh m = sample_mesh(first);
    write_mesh(dir.file("m.1"), m, "mesh");
    expect_equal(m, read_mesh(dir.file("m.1")));
    EXPECT_EQ(slurp(dir.file("m.1.poly")).rfind("# mesh\n0 2 1 1\n4 1\n", 0), 0u);
    // The .poly of a mesh refers to its .node; read as a PSLG it has the mesh's vertices.
    const Pslg g = read_poly(dir.file("m.1.poly"));
    EXPECT_EQ(g.points, m.points);
    EXPECT_EQ(g.segments, m.segments);
    EXPECT_FALSE(has_temporary(dir.file("")));
  }
}

TEST(MeshIo, EdgeFileWhenNoPoly) {
  TempDir dir;
  const TriMesh m = sample_mesh(1);
  write_node(dir.file("e.node"), m);
  write_ele(dir.file("e.ele"), m);
  write_edge(dir.file("e.edge"), m);
  expect_equal(m, read_mesh(dir.file("e")));
  const TriMesh no_segments = read_node_ele(dir.file("e.node"), dir.file("e.ele"));
  EXPECT_TRUE(no_segments.segments.empty());
  EXPECT_EQ(no_segments.triangles, m.triangles);
}

TEST(MeshIo, SixNodeTrianglesKeepTheirCorners) {
  TempDir dir;
  dir.write("q.node", "6 2 0 0\n1 0 0\n2 2 0\n3 0 2\n4 1 0\n5 1 1\n6 0 1\n");
  dir.write("q.ele", "1 6 0\n1 1 2 3 5 6 4\n");
  const TriMesh m = read_mesh(dir.file("q"));
  ASSERT_EQ(m.triangles.size(), 1u);
  EXPECT_EQ(m.triangles[0], (TriMesh::Triangle{{0, 1, 2}}));
}

TEST(MeshIo, EleProblems) {
  TempDir dir;
  dir.write("b.node", "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n");
  dir.write("b.ele", "3 4 0\n");
  EXPECT_TRUE(has_problem(problems_of([&] { read_mesh(dir.file("b")); }), 1,
                          "nodes per triangle is 4, must be 3 or 6"));
  dir.write("b.ele", "2 3 0\n0 0 1 2\n1 0 2 3\n");
  EXPECT_TRUE(has_problem(problems_of([&] { read_mesh(dir.file("b")); }), 3,
                          "triangle 1: corner 3 does not exist (vertices are numbered 0 to 2)"));
  dir.write("b.ele", "2 3 0\n0 0 1 2\n");
  EXPECT_TRUE(has_problem(problems_of([&] { read_mesh(dir.file("b")); }), 2,
                          "truncated: header of line 1 promises 2 triangles, file ends after 1"));
  dir.write("b.ele", "1 3 0\n0 0 1 2\n");
  dir.write("b.poly", "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n0 0\n0\n");
  EXPECT_TRUE(has_problem(problems_of([&] { read_mesh(dir.file("b")); }), 1, "must have an empty vertex section"));
  fs::remove(dir.file("b.poly"));
  dir.write("b.edge", "1 1\n0 0 7 1\n");
  EXPECT_TRUE(has_problem(problems_of([&] { read_mesh(dir.file("b")); }), 2, "edge 0: endpoint 7 does not exist"));
}

TEST(MeshIo, ProblemsInSeveralFilesAreReportedTogether) {
  TempDir dir;
  dir.write("two.node", "2 2 0 0\n1 0 x\n2 1 0\n");
  dir.write("two.ele", "1 3 0\n1 1 2 q\n");
  const Diagnostics d = problems_of([&] { read_mesh(dir.file("two")); });
  ASSERT_EQ(d.items().size(), 2u) << d.str();
  EXPECT_EQ(d.items()[0].file, dir.file("two.node"));
  EXPECT_EQ(d.items()[1].file, dir.file("two.ele"));
  EXPECT_TRUE(has_problem(d, 2, "triangle 1: corner 'q' is not an integer"));
}

// ---- writers ---------------------------------------------------------------------------

TEST(Writers, FormatDoubleHasSeventeenSignificantDigits) {
  EXPECT_EQ(format_double(0.1), "0.10000000000000001");
  EXPECT_EQ(format_double(100.0), "100");
  // -0 is written 0, as Triangle writes it (issue 24): the same point, and -0 == 0 on reading back.
  EXPECT_EQ(format_double(-0.0), "0");
  EXPECT_EQ(format_double(-2.5), "-2.5");  // other negatives keep their sign
  EXPECT_EQ(format_double(1e300), "1.0000000000000001e+300");
  EXPECT_EQ(format_double(std::numeric_limits<double>::denorm_min()), "4.9406564584124654e-324");
}

TEST(Writers, IoFailureNamesThePath) {
  const std::string path = "/nonexistent-drlab-dir/out.poly";
  try {
    write_poly(path, sample_pslg(1));
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    // The path, and what went wrong with it (not only the echoed path).
    EXPECT_EQ(std::string(e.what()).rfind("cannot write " + path + ": ", 0), 0u) << e.what();
  }
}

TEST(Writers, RefuseWhatNoReaderWouldAccept) {
  TempDir dir;
  Pslg g = sample_pslg(1);
  g.points[2].y = std::nan("");
  EXPECT_THROW(write_poly(dir.file("nan.poly"), g), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir.file("nan.poly")));
  EXPECT_FALSE(has_temporary(dir.file("")));
  g = sample_pslg(1);
  g.segments[0].b = 99;
  std::ostringstream out;
  EXPECT_THROW(write_poly(out, g), std::invalid_argument);
  EXPECT_TRUE(out.str().empty());
}

TEST(Writers, ReplaceAnExistingFileWhole) {
  TempDir dir;
  const std::string path = dir.write("old.poly", "garbage that is not a poly\n");
  write_poly(path, sample_pslg(0));
  expect_equal(sample_pslg(0), read_poly(path));
  EXPECT_FALSE(has_temporary(dir.file("")));
}

}  // namespace
}  // namespace drlab

namespace drlab {
namespace {

TEST(PolyErrors, VertexCountThatDisagreesWithTheLinesPresentIsNamed) {
  // Header promises 2 vertices, three follow: the third is read as the segment header.
  const Diagnostics more = parse_problems("2 2 0 0\n1 0 0\n2 1 0\n3 1 1\n1 0\n1 1 2\n0\n");
  EXPECT_TRUE(has_problem(more, 4, "header count is smaller than its number of lines")) << more.str();
  // Header promises 4 vertices, three follow: the segment header is read as vertex 4.
  const Diagnostics fewer = parse_problems("4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n1 0\n1 1 2\n0\n");
  EXPECT_TRUE(has_problem(fewer, 5, "header's count is larger than its number of lines")) << fewer.str();
}

}  // namespace
}  // namespace drlab
