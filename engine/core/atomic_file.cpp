// AtomicFile (see atomic_file.h). The stream sits on a small streambuf over the file
// descriptor rather than on std::ofstream: a failing write(2) or close(2) then reports its
// errno ("No space left on device") instead of a bare failbit, and close is checked, which
// std::ofstream's destructor would do silently.
#include "engine/core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <streambuf>
#include <vector>

namespace drlab {

class AtomicFile::Buffer : public std::streambuf {
 public:
  explicit Buffer(int fd) : fd_(fd), data_(1 << 16) { setp(data_.data(), data_.data() + data_.size()); }
  ~Buffer() override { close_fd(); }

  // The first error met (0: none), as errno.
  int error() const { return error_; }

  // Writes what is buffered and closes the descriptor; false (error() set) on failure.
  bool finish() {
    const bool flushed = drain();
    return close_fd() && flushed;
  }

  void close_fd_quietly() noexcept {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool drain() {
    if (error_ != 0) return false;
    const char* p = pbase();
    std::size_t left = static_cast<std::size_t>(pptr() - pbase());
    while (left > 0) {
      const ssize_t n = ::write(fd_, p, left);
      if (n < 0) {
        if (errno == EINTR) continue;
        error_ = errno;
        return false;
      }
      p += n;
      left -= static_cast<std::size_t>(n);
    }
    setp(data_.data(), data_.data() + data_.size());
    return true;
  }
  bool close_fd() {
    if (fd_ < 0) return error_ == 0;
    const int rc = ::close(fd_);
    fd_ = -1;
    // close(2) may report a deferred write error (NFS, quota); EINTR leaves the descriptor
    // closed on Linux, so it is not retried, and counts as success as the data was handed over.
    if (rc != 0 && errno != EINTR && error_ == 0) error_ = errno;
    return error_ == 0;
  }
  int fd_;
  int error_ = 0;
  std::vector<char> data_;
};

namespace {

std::string temp_name_beside(const std::string& path, unsigned long serial) {
  const std::filesystem::path p(path);
  std::string name(1, '.');  // appended piecewise: GCC 12 warns falsely (-Wrestrict) on "." + s
  name += p.filename().string();
  name += ".drlab-tmp-";
  name += std::to_string(::getpid());
  name += '-';
  name += std::to_string(serial);
  return (p.parent_path() / name).string();
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  static std::atomic<unsigned long> serial{0};
  if (path_.empty() || std::filesystem::path(path_).filename().empty()) {
    throw OutputError("cannot write '" + path_ + "': not a file name");
  }
  // rename(2) would replace whatever PATH is: a device such as /dev/null must not become a
  // regular file, and a directory cannot be replaced by one.
  if (struct stat st {}; ::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    throw OutputError("cannot write " + path_ + ": " +
                      (S_ISDIR(st.st_mode) ? "it is a directory" : "it is not a regular file"));
  }
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    temp_ = temp_name_beside(path_, serial++);
    // 0666 less the umask: the file gets the permissions an ordinary open would give it.
    fd = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) {
    const std::string why = std::strerror(errno);
    throw OutputError("cannot write " + path_ + ": cannot create a temporary file beside it: " + why);
  }
  buffer_ = std::make_unique<Buffer>(fd);
  stream_ = std::make_unique<std::ostream>(buffer_.get());
}

AtomicFile::~AtomicFile() {
  if (!committed_) discard();
}

std::ostream& AtomicFile::stream() { return *stream_; }

void AtomicFile::discard() noexcept {
  if (buffer_) buffer_->close_fd_quietly();
  if (!temp_.empty()) ::unlink(temp_.c_str());
  temp_.clear();
}

void AtomicFile::fail(const std::string& why) {
  discard();
  throw OutputError("cannot write " + path_ + ": " + why);
}

void AtomicFile::commit() {
  if (committed_ || temp_.empty()) throw OutputError("cannot write " + path_ + ": committed twice or discarded");
  const bool stream_ok = static_cast<bool>(*stream_);
  const bool finished = buffer_->finish();
  if (!finished || !stream_ok) {
    const int e = buffer_->error();
    fail(e != 0 ? std::string(std::strerror(e)) : std::string("the stream reported an error"));
  }
  if (std::rename(temp_.c_str(), path_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    fail("cannot rename " + temp_ + " to it: " + why);
  }
  committed_ = true;
  temp_.clear();
}

void write_file_atomically(const std::string& path, std::string_view contents) {
  AtomicFile file(path);
  file.stream().write(contents.data(), static_cast<std::streamsize>(contents.size()));
  file.commit();
}

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& body) {
  AtomicFile file(path);
  body(file.stream());
  file.commit();
}

}  // namespace drlab
