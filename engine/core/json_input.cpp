#include "engine/core/json_input.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <vector>

#include "engine/core/io.h"

namespace drlab {

namespace {

[[noreturn]] void refuse(const std::string& file, int line, const std::string& message) {
  Diagnostics d;
  d.add(file, line, message);
  throw InputError(std::move(d));
}

std::string kind_of(mode_t m) {
  if (S_ISFIFO(m)) return "a FIFO";
  if (S_ISSOCK(m)) return "a socket";
  if (S_ISDIR(m)) return "a directory";
  return "not a regular file";
}

bool allowed(mode_t m) { return S_ISREG(m) || S_ISCHR(m); }

// The first problem nlohmann would not report well: nesting beyond kMaxJsonDepth, or a
// number outside double range. One pass, strings skipped with their escapes.
struct Problem {
  int line = 0;
  std::string message;
};
std::optional<Problem> scan(std::string_view s, int first_line) {
  int line = first_line, depth = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '\n') {
      ++line;
    } else if (c == '"') {
      for (++i; i < s.size() && s[i] != '"'; ++i) {
        if (s[i] == '\\') ++i;
        else if (s[i] == '\n') ++line;  // invalid JSON; nlohmann will say so
      }
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) {
        return Problem{line, "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels (the reader's limit)"};
      }
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      std::size_t j = i;
      while (j < s.size() && (std::strchr("0123456789+-.eE", s[j]) != nullptr) && s[j] != '\0') ++j;
      const std::string token(s.substr(i, j - i));
      const double v = std::strtod(token.c_str(), nullptr);
      if (std::isinf(v)) return Problem{line, "the number " + token + " is outside the range of a double"};
      i = j - 1;
    }
  }
  return std::nullopt;
}

}  // namespace

std::string unreadable_input_reason(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return std::string("cannot open file: ") + std::strerror(errno);
  if (allowed(st.st_mode)) return "";
  return "it is " + kind_of(st.st_mode) +
         " (drlab reads its inputs from regular files: a FIFO could block the command past its time limit)";
}

std::string read_bounded_text(const std::string& path, const std::string& what, std::uint64_t max_bytes) {
  // O_NONBLOCK: opening a FIFO for reading returns at once instead of waiting for a writer;
  // the descriptor's own type then decides (fstat, no window between a check and the open).
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) refuse(path, 0, "cannot open the " + what + ": " + std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) refuse(path, 0, "cannot read the " + what + ": " + std::strerror(errno));
  if (!allowed(st.st_mode)) {
    refuse(path, 0, "the " + what + " is " + kind_of(st.st_mode) +
                        " (drlab reads its inputs from regular files: a FIFO could block the command past its "
                        "time limit)");
  }
  if (S_ISREG(st.st_mode) && static_cast<std::uint64_t>(st.st_size) > max_bytes) {
    refuse(path, 0, "the " + what + " has " + std::to_string(st.st_size) + " bytes, more than the input limit of " +
                        std::to_string(max_bytes));
  }
  std::string text;
  std::size_t line_start = 0;
  int line = 1;
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) refuse(path, 0, "cannot read the " + what + ": " + std::strerror(errno));
    if (n == 0) break;
    for (ssize_t k = 0; k < n; ++k) {
      text.push_back(buf[k]);
      if (buf[k] == '\n') {
        ++line;
        line_start = text.size();
      } else if (text.size() - line_start > kMaxLineBytes) {
        refuse(path, line, "line " + std::to_string(line) + " is longer than " + std::to_string(kMaxLineBytes) +
                               " bytes, the input line limit");
      }
    }
    if (text.size() > max_bytes) {
      refuse(path, 0, "the " + what + " is longer than the input limit of " + std::to_string(max_bytes) + " bytes");
    }
  }
  return text;
}

nlohmann::json parse_json_bounded(const std::string& text, const std::string& name, int first_line) {
  if (const auto p = scan(text, first_line)) refuse(name, p->line, p->message);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    int line = first_line;
    for (std::size_t k = 0; k + 1 < std::min<std::size_t>(e.byte, text.size() + 1); ++k) line += text[k] == '\n';
    refuse(name, line, std::string("not valid JSON: ") + e.what());
  } catch (const nlohmann::json::exception& e) {
    refuse(name, first_line, std::string("not valid JSON: ") + e.what());
  }
}

std::optional<nlohmann::json> try_parse_json_bounded(const std::string& text) {
  if (scan(text, 1)) return std::nullopt;
  nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return std::nullopt;
  return j;
}

nlohmann::json read_json_file(const std::string& path, const std::string& what) {
  return parse_json_bounded(read_bounded_text(path, what), path);
}

nlohmann::json field_or(const nlohmann::json& obj, const char* key, nlohmann::json absent) {
  if (!obj.is_object()) return absent;
  const auto it = obj.find(key);
  return it == obj.end() ? absent : *it;
}

namespace {

// The scanner of JsonLineLocator: a cursor over valid JSON that counts lines.
struct Scanner {
  const std::string& s;
  std::size_t i = 0;
  int line = 1;
  void ws() {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\n' || s[i] == '\r')) {
      if (s[i] == '\n') ++line;
      ++i;
    }
  }
  std::string str() {
    std::string out;
    ++i;  // '"'
    while (i < s.size() && s[i] != '"') {
      if (s[i] == '\\') ++i;
      if (i < s.size()) out += s[i++];
    }
    ++i;
    return out;
  }
  void skip() {  // one value; recursion bounded by kMaxJsonDepth (parse_json_bounded ran first)
    if (i >= s.size()) return;
    const char c = s[i];
    if (c == '"') {
      str();
    } else if (c == '{' || c == '[') {
      const char close = c == '{' ? '}' : ']';
      ++i;
      while (true) {
        ws();
        if (i >= s.size()) return;
        if (s[i] == close) {
          ++i;
          return;
        }
        if (c == '{') {
          str();
          ws();
          ++i;
          ws();
        }
        skip();
        ws();
        if (i < s.size() && s[i] == ',') ++i;
      }
    } else {
      while (i < s.size() && s[i] != ',' && s[i] != '}' && s[i] != ']' && s[i] != ' ' && s[i] != '\n' &&
             s[i] != '\r' && s[i] != '\t') {
        ++i;
      }
    }
  }
};

}  // namespace

int JsonLineLocator::line_of(const nlohmann::json::json_pointer& ptr) const {
  std::vector<std::string> tokens;
  for (nlohmann::json::json_pointer p = ptr; !p.empty(); p = p.parent_pointer()) tokens.push_back(p.back());
  std::reverse(tokens.begin(), tokens.end());
  Scanner sc{text_};
  for (const std::string& t : tokens) {
    sc.ws();
    if (sc.i >= sc.s.size()) return 0;
    if (sc.s[sc.i] == '{') {
      ++sc.i;
      while (true) {
        sc.ws();
        if (sc.i >= sc.s.size() || sc.s[sc.i] == '}') return 0;
        const std::string key = sc.str();
        sc.ws();
        ++sc.i;  // ':'
        sc.ws();
        if (key == t) break;
        sc.skip();
        sc.ws();
        if (sc.i < sc.s.size() && sc.s[sc.i] == ',') ++sc.i;
      }
    } else if (sc.s[sc.i] == '[') {
      ++sc.i;
      const std::size_t want = std::strtoul(t.c_str(), nullptr, 10);
      for (std::size_t k = 0; k < want; ++k) {
        sc.ws();
        sc.skip();
        sc.ws();
        if (sc.i >= sc.s.size() || sc.s[sc.i] != ',') return 0;
        ++sc.i;
      }
      sc.ws();
    } else {
      return 0;
    }
  }
  sc.ws();
  return sc.line;
}

JsonDocument::JsonDocument(std::string text, std::string name)
    : text_(std::move(text)), name_(std::move(name)), root_(parse_json_bounded(text_, name_)) {}

JsonDocument JsonDocument::read(const std::string& path, const std::string& what) {
  return JsonDocument(read_bounded_text(path, what, kMaxInputBytes), path);
}

int JsonDocument::line_of(const Pointer& p) const {
  // A missing field: the line of the nearest value that is there.
  Pointer q = p;
  while (!q.empty() && !root_.contains(q)) q = q.parent_pointer();
  return where_.line_of(q);
}

void JsonDocument::fail(const Pointer& p, const std::string& message) const {
  refuse(name_, line_of(p), (p.empty() ? std::string("/") : p.to_string()) + ": " + message);
}

const nlohmann::json& JsonDocument::value(const Pointer& p, const char* wanted) const {
  // contains() is false, never an exception, for a pointer through a non-container or an
  // array index that is not a number.
  if (!root_.contains(p)) fail(p, std::string("missing (") + wanted + " is required)");
  return root_.at(p);
}

namespace {
// "a string \"abc\"": what a field is, for a message (its text cut at 40 bytes).
std::string shown(const nlohmann::json& v) {
  std::string text = v.dump();
  if (text.size() > 40) text = text.substr(0, 40) + "...";
  return std::string(v.is_array() || v.is_object() ? "an " : "a ") + v.type_name() + " " + text;
}
}  // namespace

const nlohmann::json& JsonDocument::object(const Pointer& p) const {
  const nlohmann::json& v = value(p, "an object");
  if (!v.is_object()) fail(p, shown(v) + ", not an object");
  return v;
}

const nlohmann::json& JsonDocument::array(const Pointer& p, std::optional<std::size_t> size) const {
  const std::string wanted = size ? "an array of " + std::to_string(*size) : std::string("an array");
  const nlohmann::json& v = value(p, wanted.c_str());
  if (!v.is_array() || (size && v.size() != *size)) fail(p, shown(v) + ", not " + wanted);
  return v;
}

std::string JsonDocument::string(const Pointer& p) const {
  const nlohmann::json& v = value(p, "a string");
  if (!v.is_string()) fail(p, shown(v) + ", not a string");
  return v.get<std::string>();
}

double JsonDocument::number(const Pointer& p) const {
  const nlohmann::json& v = value(p, "a number");
  if (!v.is_number()) fail(p, shown(v) + ", not a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(p, "not a finite number");
  return x;
}

bool JsonDocument::boolean(const Pointer& p) const {
  const nlohmann::json& v = value(p, "true or false");
  if (!v.is_boolean()) fail(p, shown(v) + ", not true or false");
  return v.get<bool>();
}

std::uint64_t JsonDocument::count(const Pointer& p) const {
  const nlohmann::json& v = value(p, "a non-negative integer");
  if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0)) {
    fail(p, shown(v) + ", not a non-negative integer");
  }
  return v.get<std::uint64_t>();
}

}  // namespace drlab
