// The one way drlab writes a file. Every output (mesh .node/.ele/.poly/.edge, generated
// .poly and sidecar .json, run.json, verify.json, info --out, the corpus manifest and the
// event log) goes through AtomicFile, so that a reader -- a test, a plotting script, the
// verifier run on a mesh a crashed engine left -- only ever sees the complete old file or
// the complete new one, never a torn write, and a failure leaves nothing behind.
//
// How: the bytes go to a fresh temporary file beside PATH (same directory, hence same
// file system, where POSIX rename(2) replaces PATH atomically), named
// ".NAME.drlab-tmp-PID-N" and created with O_EXCL, so two writers of one path never share
// a temporary. Every write(2), the final flush and close(2) are checked, and commit()
// renames only after all succeeded. On any failure, and whenever an AtomicFile is
// destroyed without commit() (an exception unwinding past it), the temporary is removed.
// There is no fsync: the guarantee is against torn files and leftovers seen by other
// processes, not against power loss, which would cost every mesh write a disk sync.
#pragma once

#include <functional>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace drlab {

// A file could not be written. The message names the final path and the reason.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class AtomicFile {
 public:
  // Creates the temporary file beside `path`. Throws OutputError (nothing is created)
  // when the directory does not exist or is not writable.
  explicit AtomicFile(std::string path);
  // Without a successful commit(): closes and removes the temporary; PATH is untouched.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // The stream to write to (binary: bytes go out as given). A failed write sets badbit;
  // commit() then reports it.
  std::ostream& stream();
  // Flushes and closes the temporary, checking both, then renames it to PATH. Throws
  // OutputError (after removing the temporary) on any failure, including an earlier
  // failed write. Call at most once.
  void commit();

  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return temp_; }

 private:
  class Buffer;
  [[noreturn]] void fail(const std::string& why);
  void discard() noexcept;
  std::string path_;
  std::string temp_;
  std::unique_ptr<Buffer> buffer_;
  std::unique_ptr<std::ostream> stream_;
  bool committed_ = false;
};

// Writes `contents` to `path` atomically. Throws OutputError.
void write_file_atomically(const std::string& path, std::string_view contents);
// Writes what `body` puts on the stream to `path` atomically; if `body` throws, nothing is
// written and the exception propagates. Throws OutputError.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& body);

}  // namespace drlab
