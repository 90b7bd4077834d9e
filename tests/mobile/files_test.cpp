// The phone's own files: bundled assets copied out of the package once per install, a picked
// document copied in under a safe name, the newest export found for the share sheet, messages
// from the OS's threads.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <mobile/bundled_assets.h>
#include <mobile/exports.h>
#include <mobile/inbox.h>
#include <mobile/phone_folders.h>
#include <mobile/picked_file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
using namespace posable;

namespace {

fs::path fresh_folder(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("posable_mobile_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// An APK's assets in memory.
struct MemoryAssets final : mobile::AssetReader {
  std::map<std::string, std::vector<std::string>> folders;
  std::map<std::string, std::string> files;
  int reads = 0;
  std::vector<std::string> list(const std::string& folder) override {
    const auto it = folders.find(folder);
    return it == folders.end() ? std::vector<std::string>{} : it->second;
  }
  bool read(const std::string& path, std::vector<std::uint8_t>& bytes) override {
    ++reads;
    const auto it = files.find(path);
    if (it == files.end()) return false;
    bytes.assign(it->second.begin(), it->second.end());
    return true;
  }
};

MemoryAssets apk() {
  MemoryAssets a;
  a.folders["models"] = {"trex.glb"};
  a.folders["fonts"] = {"DejaVuSans.ttf", "LICENSE"};
  a.files["models/trex.glb"] = std::string("glTF\x02\0\0\0", 8);
  a.files["fonts/DejaVuSans.ttf"] = "font";
  a.files["fonts/LICENSE"] = "licence";
  return a;
}

const std::vector<std::string> bundled = {"models", "fonts"};

}  // namespace

TEST(BundledAssets, CopiesOncePerInstallAndReplacesOnUpdate) {
  const fs::path dir = fresh_folder("assets");
  const fs::path dest = dir / "assets";
  MemoryAssets a = apk();
  ASSERT_EQ(mobile::extract_assets(a, bundled, dest.string(), "1234-5678"), "");
  EXPECT_EQ(slurp(dest / "models" / "trex.glb"), std::string("glTF\x02\0\0\0", 8));
  EXPECT_EQ(slurp(dest / "fonts" / "LICENSE"), "licence");
  EXPECT_EQ(a.reads, 3);

  // The same install: nothing is read again.
  ASSERT_EQ(mobile::extract_assets(a, bundled, dest.string(), "1234-5678"), "");
  EXPECT_EQ(a.reads, 3);

  // An update with a font less: the old copy is replaced whole, nothing of it stays.
  a.folders["fonts"] = {"DejaVuSans.ttf"};
  a.files["fonts/DejaVuSans.ttf"] = "font 2";
  ASSERT_EQ(mobile::extract_assets(a, bundled, dest.string(), "1300-9999"), "");
  EXPECT_EQ(slurp(dest / "fonts" / "DejaVuSans.ttf"), "font 2");
  EXPECT_FALSE(fs::exists(dest / "fonts" / "LICENSE"));
  EXPECT_FALSE(fs::exists(dir / "assets.new"));
  EXPECT_FALSE(fs::exists(dir / "assets.old"));
}

TEST(BundledAssets, AFailedCopyLeavesTheOldOneAndSaysWhat) {
  const fs::path dir = fresh_folder("assets_bad");
  const fs::path dest = dir / "assets";
  MemoryAssets good = apk();
  ASSERT_EQ(mobile::extract_assets(good, bundled, dest.string(), "1"), "");

  MemoryAssets unreadable = apk();
  unreadable.files.erase("fonts/LICENSE");
  std::string error = mobile::extract_assets(unreadable, bundled, dest.string(), "2");
  EXPECT_NE(error.find("fonts/LICENSE"), std::string::npos) << error;

  MemoryAssets hostile = apk();
  hostile.folders["models"] = {"../../escape.glb"};
  hostile.files["models/../../escape.glb"] = "x";
  error = mobile::extract_assets(hostile, bundled, dest.string(), "3");
  EXPECT_NE(error.find("escape"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(dir / "escape.glb"));

  MemoryAssets empty = apk();
  empty.folders.erase("models");
  error = mobile::extract_assets(empty, bundled, dest.string(), "4");
  EXPECT_NE(error.find("models"), std::string::npos) << error;

  // The first copy is there, whole, and still counts as the current one for its stamp.
  EXPECT_EQ(slurp(dest / "fonts" / "LICENSE"), "licence");
  EXPECT_EQ(slurp(dest / ".stamp"), "1");
  EXPECT_FALSE(fs::exists(dir / "assets.new"));
}

TEST(PickedFile, NamesAreMadeSafe) {
  EXPECT_EQ(mobile::picked_file_name("dragon.glb"), "dragon.glb");
  EXPECT_EQ(mobile::picked_file_name("../../etc/passwd"), "passwd");
  EXPECT_EQ(mobile::picked_file_name("C:\\Users\\me\\bunny.obj"), "bunny.obj");
  EXPECT_EQ(mobile::picked_file_name(".hidden.stl"), "hidden.stl");
  EXPECT_EQ(mobile::picked_file_name(std::string("a\nb\x01.ply")), "ab.ply");
  EXPECT_EQ(mobile::picked_file_name(""), "model");
  EXPECT_EQ(mobile::picked_file_name(".glb"), "glb");
  EXPECT_EQ(mobile::picked_file_name("..."), "model");
  // Long names are cut to 120 bytes, the extension kept, never inside a UTF-8 character.
  std::string long_name;
  for (int i = 0; i < 100; ++i) long_name += "\xc3\xa9";  // é
  const std::string cut = mobile::picked_file_name(long_name + ".glb");
  EXPECT_LE(cut.size(), 120u);
  EXPECT_EQ(cut.substr(cut.size() - 4), ".glb");
  EXPECT_EQ(cut.size() % 2, 0u);
}

TEST(PickedFile, CopiesFromADescriptorUnderANewName) {
  const fs::path dir = fresh_folder("picked");
  write(dir / "source.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const fs::path into = dir / "picked";
  std::string first, second;
  for (std::string* path : {&first, &second}) {
    const int fd = ::open((dir / "source.obj").c_str(), O_RDONLY);
    ASSERT_GE(fd, 0);
    EXPECT_EQ(mobile::copy_picked_file(fd, "triangle.obj", into.string(), *path), "");
    ::close(fd);
  }
  EXPECT_EQ(fs::path(first).filename(), "triangle.obj");
  EXPECT_EQ(fs::path(second).filename(), "triangle-2.obj");
  EXPECT_EQ(slurp(second), slurp(dir / "source.obj"));
}

TEST(PickedFile, TooLargeEmptyOrUnreadableLeavesNothing) {
  const fs::path dir = fresh_folder("picked_bad");
  write(dir / "big.stl", std::string(5000, 'x'));
  write(dir / "empty.stl", "");
  const fs::path into = dir / "picked";
  std::string path;
  int fd = ::open((dir / "big.stl").c_str(), O_RDONLY);
  std::string error = mobile::copy_picked_file(fd, "big.stl", into.string(), path, 4096);
  ::close(fd);
  EXPECT_NE(error.find("larger"), std::string::npos) << error;
  fd = ::open((dir / "empty.stl").c_str(), O_RDONLY);
  error = mobile::copy_picked_file(fd, "empty.stl", into.string(), path);
  ::close(fd);
  EXPECT_NE(error.find("empty"), std::string::npos) << error;
  error = mobile::copy_picked_file(-1, "gone.stl", into.string(), path);
  EXPECT_NE(error.find("cannot read gone.stl"), std::string::npos) << error;
  EXPECT_TRUE(fs::is_empty(into));
  EXPECT_TRUE(path.empty());
}

TEST(Exports, TheNewestExportIsSharedWithItsType) {
  const fs::path dir = fresh_folder("exports");
  EXPECT_EQ(mobile::newest_export(dir.string()), "");
  EXPECT_EQ(mobile::newest_export((dir / "missing").string()), "");
  write(dir / "trex-posed.glb", "a");
  write(dir / "trex.png", "b");
  write(dir / "notes.txt", "c");
  const auto now = fs::file_time_type::clock::now();
  fs::last_write_time(dir / "trex-posed.glb", now - std::chrono::seconds(10));
  fs::last_write_time(dir / "trex.png", now - std::chrono::seconds(20));
  fs::last_write_time(dir / "notes.txt", now);
  EXPECT_EQ(fs::path(mobile::newest_export(dir.string())).filename(), "trex-posed.glb");
  write(dir / "trex-baked.GLB", "d");
  EXPECT_EQ(fs::path(mobile::newest_export(dir.string())).filename(), "trex-baked.GLB");

  EXPECT_STREQ(mobile::mime_type("a/b/trex-baked.GLB"), "model/gltf-binary");
  EXPECT_STREQ(mobile::mime_type("x.gltf"), "model/gltf+json");
  EXPECT_STREQ(mobile::mime_type("x.png"), "image/png");
  EXPECT_STREQ(mobile::mime_type("x"), "application/octet-stream");
}

TEST(Inbox, TakesWhatEveryThreadPostedInOrder) {
  mobile::Inbox<int> inbox;
  std::vector<std::thread> threads;
  threads.reserve(4);
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&inbox, t] {
      for (int i = 0; i < 100; ++i) inbox.post(t * 1000 + i);
    });
  }
  std::vector<int> got;
  while (got.size() < 400) {
    for (int m : inbox.take()) got.push_back(m);
  }
  for (std::thread& t : threads) t.join();
  EXPECT_TRUE(inbox.take().empty());
  for (int t = 0; t < 4; ++t) {
    int last = -1;
    for (int m : got) {
      if (m / 1000 == t) {
        EXPECT_GT(m, last);
        last = m;
      }
    }
    EXPECT_EQ(last, t * 1000 + 99);
  }
}

TEST(PhoneFolders, TheCoreGetsItsFoldersAndResumesASavedSession) {
  const fs::path dir = fresh_folder("folders");
  const mobile::PhoneFolders f = mobile::folders_under(dir.string());
  EXPECT_EQ(fs::path(f.assets), dir / "assets");
  ASSERT_EQ(mobile::make_folders(f), "");
  EXPECT_TRUE(fs::is_directory(f.state) && fs::is_directory(f.exports) &&
              fs::is_directory(f.picked));
  const app::Host host = mobile::phone_host(f, nullptr);
  EXPECT_EQ(host.asset_dir, f.assets);
  EXPECT_EQ(host.state_dir, f.state);
  EXPECT_EQ(host.export_dir, f.exports);
  EXPECT_EQ(host.model_dirs, (std::vector<std::string>{f.picked, f.exports}));
  EXPECT_FALSE(host.source);
  EXPECT_FALSE(mobile::phone_options(f).resume);
  write(fs::path(f.state) / "session.json", "{}");
  EXPECT_TRUE(mobile::phone_options(f).resume);

  write(dir / "blocked", "a file where a folder should be");
  const mobile::PhoneFolders bad = mobile::folders_under((dir / "blocked").string());
  EXPECT_NE(mobile::make_folders(bad).find("blocked"), std::string::npos);
}
