// engine/core/json_input.h and event_log_reader.h (issue 26, requirement 3): JSON and JSON-lines
// inputs are read bounded and typed, every refusal an InputError naming the file and the line.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "engine/core/event_log_reader.h"
#include "engine/core/json_input.h"

namespace {

namespace fs = std::filesystem;
using drlab::InputError;

// The one problem of an InputError as "file:line: message".
template <class F>
std::string refusal(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().items().size(), 1u);
    return e.diagnostics().items().front().str();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

TEST(JsonInput, NestingBeyondTheLimitIsRefusedWithItsLineBeforeParsing) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const std::string text = "{\n\"a\": 1,\n\"d\": " + deep + "}\n";
  EXPECT_EQ(refusal([&] { (void)drlab::parse_json_bounded(text, "c.json"); }).rfind("c.json:3: JSON nested deeper", 0), 0u);
  // At the limit it parses.
  const std::string ok = std::string(drlab::kMaxJsonDepth, '[') + std::string(drlab::kMaxJsonDepth, ']');
  EXPECT_TRUE(drlab::parse_json_bounded(ok, "ok.json").is_array());
  // Brackets inside strings are not nesting.
  EXPECT_TRUE(drlab::parse_json_bounded("{\"s\": \"" + std::string(1000, '[') + "\"}", "s.json").is_object());
}

TEST(JsonInput, ANumberBeyondDoubleRangeAndASyntaxErrorNameTheirLines) {
  EXPECT_EQ(refusal([] { (void)drlab::parse_json_bounded("{\n\"t\":\n1e400}", "n.json"); }),
            "n.json:3: the number 1e400 is outside the range of a double");
  EXPECT_EQ(refusal([] { (void)drlab::parse_json_bounded("{\n\"t\": -1e400}", "n.json"); }).rfind("n.json:2:", 0), 0u);
  EXPECT_EQ(refusal([] { (void)drlab::parse_json_bounded("{\n\"t\": 1,,\n}", "s.json"); }).rfind("s.json:2: not valid JSON", 0),
            0u);
  EXPECT_FALSE(drlab::try_parse_json_bounded("[1e400]").has_value());
  EXPECT_TRUE(drlab::try_parse_json_bounded("[1e-400, 1e300]").has_value());
}

class JsonFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("drlab_json_input_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(JsonFiles, AFifoIsRefusedWithoutWaitingForAWriter) {
  const fs::path fifo = dir_ / "f.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  EXPECT_NE(refusal([&] { (void)drlab::read_bounded_text(fifo.string(), "suite configuration"); }).find("a FIFO"),
            std::string::npos);
  EXPECT_NE(drlab::unreadable_input_reason(fifo.string()).find("FIFO"), std::string::npos);
  EXPECT_EQ(drlab::unreadable_input_reason("/dev/null"), "");  // a character device is read (bounded)
}

TEST_F(JsonFiles, TheFileAndLineLimitsHold) {
  const fs::path big = dir_ / "big.jsonl";
  std::ofstream(big) << std::string(2000, 'x') << "\n";
  EXPECT_NE(refusal([&] { (void)drlab::read_bounded_text(big.string(), "event log", 1000); }).find("more than the input limit"),
            std::string::npos);
  EXPECT_EQ(refusal([] { (void)drlab::read_bounded_text("/dev/zero", "event log"); }),
            "/dev/zero:1: line 1 is longer than 1048576 bytes, the input line limit");
}

TEST(JsonLinesReader, TypeConfusedFieldsAreRefusedWithFileAndLine) {
  const auto field = [](const std::string& line, auto read) {
    return refusal([&] {
      drlab::JsonLinesReader r("{\"kind\":\"input\"}\n\n" + line + "\n", "e.jsonl");
      nlohmann::json e;
      ASSERT_TRUE(r.next(e));
      ASSERT_TRUE(r.next(e));
      read(r, e);
    });
  };
  EXPECT_EQ(field(R"({"kind": 1})", [](auto& r, auto& e) { (void)r.string_field(e, "kind"); }),
            "e.jsonl:3: field \"kind\" is a number, not a string");
  EXPECT_EQ(field(R"({"id": "4"})", [](auto& r, auto& e) { (void)r.index_field(e, "id"); }).rfind("e.jsonl:3: field \"id\"", 0),
            0u);
  EXPECT_EQ(field(R"({"y": [0.5]})", [](auto& r, auto& e) { (void)r.number_field(e, "y"); }),
            "e.jsonl:3: field \"y\" is a array, not a number");
  EXPECT_EQ(field(R"({"subsegment": [0, "1"]})", [](auto& r, auto& e) { (void)r.index_pair_field(e, "subsegment"); })
                .rfind("e.jsonl:3: field \"subsegment\"", 0),
            0u);
  EXPECT_EQ(field(R"({"x": 1})", [](auto& r, auto& e) { (void)r.number_field(e, "y"); }), "e.jsonl:3: no field \"y\"");
  // A line that is not an object.
  EXPECT_EQ(refusal([] {
              drlab::JsonLinesReader r("[1]\n", "e.jsonl");
              nlohmann::json e;
              (void)r.next(e);
            }),
            "e.jsonl:1: not a JSON object");
}

}  // namespace

namespace {

// JsonDocument: every typed field is read or refused with the line its value starts on (for a
// missing field, the line of the nearest value that is there), never a nlohmann exception.
TEST(JsonDocument, TypedFieldsNameTheirPointerAndLine) {
  const std::string text = "{\n  \"a\": {\n    \"n\": 2.5,\n    \"s\": \"x\",\n    \"list\": [\n      1,\n      [3, 4]\n    ]\n  }\n}\n";
  const drlab::JsonDocument doc(text, "d.json");
  using P = drlab::JsonDocument::Pointer;
  EXPECT_EQ(doc.number(P("/a/n")), 2.5);
  EXPECT_EQ(doc.string(P("/a/s")), "x");
  EXPECT_EQ(doc.count(P("/a/list/0")), 1u);
  EXPECT_EQ(doc.array(P("/a/list/1"), 2).size(), 2u);
  EXPECT_EQ(doc.line_of(P("/a/list/1")), 7);
  EXPECT_EQ(doc.line_of(P("/a/list/1/1")), 7);
  EXPECT_EQ(refusal([&] { (void)doc.number(P("/a/s")); }), "d.json:4: /a/s: a string \"x\", not a number");
  EXPECT_EQ(refusal([&] { (void)doc.boolean(P("/a/n")); }), "d.json:3: /a/n: a number 2.5, not true or false");
  EXPECT_EQ(refusal([&] { (void)doc.array(P("/a/list"), 3); }).rfind("d.json:5: /a/list: an array", 0), 0u);
  // Missing: at the nearest enclosing value's line, also through a number or past an array's end.
  EXPECT_EQ(refusal([&] { (void)doc.number(P("/a/missing")); }), "d.json:2: /a/missing: missing (a number is required)");
  EXPECT_EQ(refusal([&] { (void)doc.number(P("/a/n/deeper")); }).rfind("d.json:3: /a/n/deeper: missing", 0), 0u);
  EXPECT_EQ(refusal([&] { (void)doc.count(P("/a/list/9")); }).rfind("d.json:5: /a/list/9: missing", 0), 0u);
  EXPECT_EQ(refusal([&] { (void)doc.count(P("/a/list/1")); }).rfind("d.json:7: /a/list/1: an array", 0), 0u);
  EXPECT_EQ(refusal([&] { (void)doc.object(P("/a/list")); }).rfind("d.json:5: /a/list: an array", 0), 0u);
}

}  // namespace
