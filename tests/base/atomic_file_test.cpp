// The one atomic writer: the target is always its old content or the new one, whole; nothing is
// left behind on failure; concurrent writers each land whole.

#include <base/atomic_file.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace posable {
namespace {

namespace fs = std::filesystem;

class Scratch {
 public:
  explicit Scratch(const std::string& tag)
      : path_(fs::temp_directory_path() / ("posable_" + tag + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t entries(const fs::path& folder) {
  return static_cast<std::size_t>(
      std::distance(fs::directory_iterator(folder), fs::directory_iterator()));
}

TEST(AtomicFile, WritesAndReplacesLeavingNothingElse) {
  Scratch dir("atomic_replace");
  const fs::path target = dir.path() / "state.json";
  ASSERT_TRUE(write_file_atomic(target, "first").ok());
  EXPECT_EQ(read(target), "first");
  const std::string big(3'000'000, 'x');
  ASSERT_TRUE(write_file_atomic(target, big).ok());
  EXPECT_EQ(read(target), big);
  ASSERT_TRUE(write_file_atomic(target, "").ok());
  EXPECT_EQ(read(target), "");
  EXPECT_EQ(entries(dir.path()), 1u);  // no temporary file left over
}

TEST(AtomicFile, NewFilesFollowTheUmask) {
  Scratch dir("atomic_mode");
  const fs::path target = dir.path() / "out.glb";
  const mode_t old = ::umask(022);
  ASSERT_TRUE(write_file_atomic(target, "x").ok());
  ::umask(old);
  EXPECT_EQ(fs::status(target).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read |
                fs::perms::others_read);
}

TEST(AtomicFile, FailuresNameTheFileAndChangeNothing) {
  Scratch dir("atomic_fail");
  const fs::path missing = dir.path() / "no" / "such" / "folder" / "a.txt";
  const Status s = write_file_atomic(missing, "x");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find(missing.string()), std::string::npos) << s.message();
  EXPECT_FALSE(fs::exists(dir.path() / "no"));
  ASSERT_TRUE(write_file_atomic(missing, "x", {.create_folder = true}).ok());
  EXPECT_EQ(read(missing), "x");

  // A folder where the file should go: the rename fails, the folder and its content stay.
  fs::create_directories(dir.path() / "taken" / "inside");
  const Status onto_folder = write_file_atomic(dir.path() / "taken", "x");
  ASSERT_FALSE(onto_folder.ok());
  EXPECT_TRUE(fs::is_directory(dir.path() / "taken" / "inside"));
  EXPECT_EQ(entries(dir.path()), 2u);  // "no" and "taken": the temporary file is gone

  EXPECT_FALSE(write_file_atomic(dir.path() / "", "x").ok());
}

// The disk filling up mid-write (here a file size limit, which fails write() the same way):
// the old file stays whole and no temporary is left.
TEST(AtomicFile, AFullDiskKeepsTheOldFile) {
  Scratch dir("atomic_full");
  const fs::path target = dir.path() / "session.json";
  ASSERT_TRUE(write_file_atomic(target, "the old state").ok());
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{4096, 4096};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    const Status s = write_file_atomic(target, std::string(100'000, 'n'));
    ::_exit(s.ok() ? 1 : (s.message().find(target.string()) != std::string::npos ? 0 : 2));
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(read(target), "the old state");
  EXPECT_EQ(entries(dir.path()), 1u);
}

TEST(AtomicFile, ConcurrentWritersEachLandWhole) {
  Scratch dir("atomic_threads");
  const fs::path target = dir.path() / "shared.bin";
  std::vector<std::string> contents;
  contents.reserve(8);
  for (int t = 0; t < 8; ++t) contents.push_back(std::string(20'000 + 1000 * t, char('a' + t)));
  std::vector<std::thread> threads;
  threads.reserve(8);
  std::vector<int> failures(8, 0);
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 25; ++i)
        failures[t] += write_file_atomic(target, contents[t]).ok() ? 0 : 1;
    });
  }
  for (std::thread& t : threads) t.join();
  for (int f : failures) EXPECT_EQ(f, 0);
  const std::string last = read(target);
  bool whole = false;
  for (const std::string& c : contents) whole |= last == c;
  EXPECT_TRUE(whole) << last.size();
  EXPECT_EQ(entries(dir.path()), 1u);
}

TEST(AtomicFile, SyncsFilesAndFolders) {
  Scratch dir("atomic_sync");
  std::ofstream(dir.path() / "video.avi") << "frames";
  EXPECT_TRUE(sync_file(dir.path() / "video.avi").ok());
  EXPECT_TRUE(sync_folder(dir.path()).ok());
  EXPECT_FALSE(sync_file(dir.path() / "missing").ok());
  EXPECT_FALSE(sync_folder(dir.path() / "missing").ok());
}

}  // namespace
}  // namespace posable
