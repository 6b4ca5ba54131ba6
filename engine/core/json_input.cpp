#include "engine/core/json_input.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string_view>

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

}  // namespace drlab
