// AtomicFile (engine/core/atomic_file.h): a successful write leaves exactly the final file;
// every failure (missing or read-only directory, a directory in the way of the rename, a
// body that throws, destruction without commit) reports an error and leaves no file and no
// temporary behind, and an existing file is either kept whole or replaced whole.
#include "engine/core/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "engine/core/io.h"

namespace drlab {
namespace {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() /
            ("drlab_test_atomic_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

// Names of the entries of `dir` (temporaries included: they start with '.').
std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const OutputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected OutputError";
  return {};
}

TEST(AtomicFile, SuccessLeavesExactlyTheFinalFile) {
  TempDir dir;
  write_file_atomically(dir.file("a.json"), "{}\n");
  EXPECT_EQ(entries(dir.path()), std::set<std::string>{"a.json"});
  EXPECT_EQ(slurp(dir.path() / "a.json"), "{}\n");
  // The permissions are those of an ordinary open (0666 less the umask), not a temporary's 0600.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  struct stat st {};
  ASSERT_EQ(::stat(dir.file("a.json").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask);
}

TEST(AtomicFile, LargeBodiesAreWrittenWhole) {
  TempDir dir;
  std::string big;
  for (int i = 0; i < 200000; ++i) big += std::to_string(i) + '\n';  // well over the buffer
  write_file_atomically(dir.file("big.txt"), [&](std::ostream& out) {
    for (std::size_t i = 0; i < big.size(); i += 777) out << big.substr(i, 777);
  });
  EXPECT_EQ(slurp(dir.path() / "big.txt"), big);
  EXPECT_EQ(entries(dir.path()), std::set<std::string>{"big.txt"});
}

TEST(AtomicFile, TheFileAppearsOnlyAtCommit) {
  TempDir dir;
  AtomicFile f(dir.file("late.txt"));
  f.stream() << "written";
  EXPECT_FALSE(fs::exists(dir.path() / "late.txt"));
  EXPECT_EQ(fs::path(f.temp_path()).parent_path(), dir.path());  // same directory: rename is atomic
  f.commit();
  EXPECT_EQ(slurp(dir.path() / "late.txt"), "written");
  EXPECT_EQ(entries(dir.path()), std::set<std::string>{"late.txt"});
}

TEST(AtomicFile, NonexistentDirectoryIsAnErrorThatLeavesNothing) {
  TempDir dir;
  const std::string path = dir.file("missing/sub/out.json");
  const std::string what = error_of([&] { write_file_atomically(path, "x"); });
  EXPECT_NE(what.find(path), std::string::npos) << what;
  EXPECT_NE(what.find("No such file or directory"), std::string::npos) << what;
  EXPECT_TRUE(entries(dir.path()).empty());
}

TEST(AtomicFile, AFileInPlaceOfTheDirectoryIsAnErrorThatLeavesNothing) {
  TempDir dir;
  write_file_atomically(dir.file("plain"), "not a directory\n");
  const std::string what = error_of([&] { write_file_atomically(dir.file("plain/out.json"), "x"); });
  EXPECT_NE(what.find("Not a directory"), std::string::npos) << what;
  EXPECT_EQ(entries(dir.path()), std::set<std::string>{"plain"});
}

TEST(AtomicFile, NonWritableDirectoryIsAnErrorThatLeavesNothing) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only directories";
  TempDir dir;
  const fs::path ro = dir.path() / "ro";
  fs::create_directories(ro);
  fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
  const std::string what = error_of([&] { write_file_atomically((ro / "out.json").string(), "x"); });
  EXPECT_NE(what.find("Permission denied"), std::string::npos) << what;
  fs::permissions(ro, fs::perms::owner_all);
  EXPECT_TRUE(entries(ro).empty());
}

TEST(AtomicFile, FailedRenameRemovesTheTemporary) {
  TempDir dir;
  // The directory appears after the temporary was made (a directory there from the start is
  // refused by the constructor, below), so the rename itself fails.
  AtomicFile file(dir.file("taken"));
  file.stream() << "x";
  fs::create_directories(dir.path() / "taken" / "inside");  // a non-empty directory cannot be replaced
  std::string what;
  try {
    file.commit();
  } catch (const OutputError& e) {
    what = e.what();
  }
  EXPECT_NE(what.find("cannot rename"), std::string::npos) << what;
  EXPECT_EQ(entries(dir.path()), std::set<std::string>{"taken"});
  EXPECT_TRUE(fs::is_directory(dir.path() / "taken" / "inside"));
}

// rename(2) would replace a device node such as /dev/null with a regular file: a target that
// exists and is not a regular file is refused before anything is created.
TEST(AtomicFile, ATargetThatIsNotARegularFileIsRefused) {
  TempDir dir;
  fs::create_directories(dir.path() / "a-directory");
  const std::string what = error_of([&] { write_file_atomically(dir.file("a-directory"), "x"); });
  EXPECT_NE(what.find("it is a directory"), std::string::npos) << what;
  EXPECT_EQ(entries(dir.path()), std::set<std::string>{"a-directory"});
  EXPECT_NE(error_of([&] { AtomicFile f("/dev/null"); }).find("not a regular file"), std::string::npos);
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST(AtomicFile, AThrowingBodyKeepsTheOldFileWhole) {
  TempDir dir;
  write_file_atomically(dir.file("keep.txt"), "old\n");
  EXPECT_THROW(write_file_atomically(dir.file("keep.txt"),
                                     [](std::ostream& out) {
                                       out << "half of the new";
                                       throw std::invalid_argument("no");
                                     }),
               std::invalid_argument);
  EXPECT_EQ(slurp(dir.path() / "keep.txt"), "old\n");
  EXPECT_EQ(entries(dir.path()), std::set<std::string>{"keep.txt"});
  write_file_atomically(dir.file("keep.txt"), "new\n");
  EXPECT_EQ(slurp(dir.path() / "keep.txt"), "new\n");
}

TEST(AtomicFile, DestructionWithoutCommitLeavesNothing) {
  TempDir dir;
  {
    AtomicFile f(dir.file("never.txt"));
    f.stream() << "lost";
    EXPECT_TRUE(fs::exists(f.temp_path()));
  }
  EXPECT_TRUE(entries(dir.path()).empty());
}

TEST(AtomicFile, AFailedWriteIsReportedAtCommit) {
  TempDir dir;
  AtomicFile f(dir.file("bad.txt"));
  f.stream() << "something";
  f.stream().setstate(std::ios::badbit);  // what a failed write(2) leaves on the stream
  EXPECT_THROW(f.commit(), OutputError);
  EXPECT_TRUE(entries(dir.path()).empty());
}

TEST(AtomicFile, TwoWritersOfOnePathDoNotShareATemporary) {
  TempDir dir;
  AtomicFile a(dir.file("same.txt")), b(dir.file("same.txt"));
  EXPECT_NE(a.temp_path(), b.temp_path());
  a.stream() << "a";
  b.stream() << "b";
  a.commit();
  b.commit();
  EXPECT_EQ(slurp(dir.path() / "same.txt"), "b");
  EXPECT_EQ(entries(dir.path()), std::set<std::string>{"same.txt"});
}

// The mesh and PSLG writers of io.h go through AtomicFile too.
TEST(AtomicFile, MeshWritersLeaveNothingOnFailure) {
  TempDir dir;
  TriMesh m;
  m.points = {{0, 0}, {1, 0}, {0, 1}};
  m.triangles = {TriMesh::Triangle{{0, 1, 2}}};
  EXPECT_THROW(write_mesh(dir.file("nowhere/mesh"), m), OutputError);
  EXPECT_TRUE(entries(dir.path()).empty());
  write_mesh(dir.file("mesh"), m);
  EXPECT_EQ(entries(dir.path()), (std::set<std::string>{"mesh.ele", "mesh.node", "mesh.poly"}));
}

}  // namespace
}  // namespace drlab
