// What the libFuzzer targets of fuzz/ share: how a contract violation is reported (a message
// on stderr, then __builtin_trap, so that libFuzzer saves the input as a reproducer), a private
// scratch directory for the readers that take paths, and the multi-file input format.
//
// One fuzz input may stand for several Triangle-format files (README, "Fuzzing"): it is cut at
// lines that are exactly `#@node`, `#@ele` or `#@edge`; the text before the first cut is the
// .poly, and each cut starts the file its name says. Because '#' starts a comment in every
// Triangle format, a cut line is harmless to a reader that sees it, and the mutators can move,
// drop or duplicate cuts without making the input meaningless.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "engine/core/diagnostics.h"

namespace drlab::fuzz {

// Prints what was violated and traps: libFuzzer reports a crash and writes crash-<sha1>.
[[noreturn]] inline void violated(const std::string& contract, const std::string& detail = "") {
  std::fprintf(stderr, "\n=== drlab fuzz: contract violated: %s\n%s\n", contract.c_str(), detail.c_str());
  std::fflush(stderr);
  __builtin_trap();
}

struct Files {
  std::string poly, node, ele, edge;
  bool has_node = false, has_ele = false, has_edge = false;
};

inline Files split_files(const std::uint8_t* data, std::size_t size) {
  Files f;
  std::string* target = &f.poly;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    const std::size_t next = end == std::string_view::npos ? text.size() : end + 1;
    std::string_view line = text.substr(pos, (end == std::string_view::npos ? text.size() : end) - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line == "#@node") {
      target = &f.node, f.has_node = true;
    } else if (line == "#@ele") {
      target = &f.ele, f.has_ele = true;
    } else if (line == "#@edge") {
      target = &f.edge, f.has_edge = true;
    } else {
      target->append(text.substr(pos, next - pos));
    }
    pos = next;
  }
  return f;
}

// A directory of this process's own (removed at exit), for readers that take paths.
inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    std::string tmpl = (std::filesystem::temp_directory_path() / "drlab-fuzz-XXXXXX").string();
    if (::mkdtemp(tmpl.data()) == nullptr) violated("harness: cannot create a scratch directory");
    std::atexit([] { std::error_code ec; std::filesystem::remove_all(scratch_dir(), ec); });
    return std::filesystem::path(tmpl);
  }();
  return dir;
}

// Writes `text` to scratch/name, or removes scratch/name when !present (so that a reader that
// looks for an optional file beside another sees exactly what the input says).
inline std::string put_file(const std::string& name, const std::string& text, bool present = true) {
  const std::string path = (scratch_dir() / name).string();
  if (!present) {
    std::error_code ec;
    std::filesystem::remove(path, ec);
    return path;
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) violated("harness: cannot write " + path);
  return path;
}

// The readers' contract (engine/core/io.h): every problem is reported with the file it is in
// and a line (all but "cannot open"). An InputError with no problem, or a problem naming
// no file, is a violation; `files` are the paths the reader may name.
inline void check_input_error(const InputError& e, std::initializer_list<std::string_view> files) {
  const Diagnostics& d = e.diagnostics();
  if (d.empty()) violated("InputError without a problem", e.what());
  for (const Diagnostic& p : d.items()) {
    bool known = false;
    for (std::string_view f : files) known = known || p.file == f;
    if (!known) violated("a problem names a file that was not read: '" + p.file + "'", p.str());
    // A file that cannot be opened is the one problem that has no line.
    const bool unopened = p.message.starts_with("cannot open");
    if (p.line < 1 && !unopened) violated("a problem without a line number (file:line)", p.str());
    if (p.message.empty()) violated("a problem without a message", p.str());
  }
}

}  // namespace drlab::fuzz
