// Calibration and board files: the project's reader against what OpenCV's FileStorage writes in
// each of its formats, its writer against what FileStorage reads, hand-written YAML, and broken
// files.

#include <ar/marker_source.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <string>

namespace posable::ar {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "posable_marker_files_test";
  fs::create_directories(dir);
  return dir / name;
}

fs::path write_text(const std::string& name, const std::string& text) {
  fs::path file = scratch(name);
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

// A calibration and a board written by FileStorage itself, in the format `ext` picks.
void write_with_opencv(const std::string& ext, fs::path& calibration, fs::path& board) {
  calibration = scratch("opencv_calibration" + ext);
  {
    cv::FileStorage out(calibration.string(), cv::FileStorage::WRITE);
    ASSERT_TRUE(out.isOpened());
    out << "image_width" << 640 << "image_height" << 480;
    out << "camera_matrix" << cv::Mat(cv::Matx33d(652.5, 0, 347.25, 0, 650.75, 199.5, 0, 0, 1));
    out << "distortion_coefficients"
        << cv::Mat(cv::Matx<double, 1, 5>(-0.4356, 0.2757, 1.47e-4, -1.095e-3, -0.13));
  }
  board = scratch("opencv_board" + ext);
  cv::FileStorage out(board.string(), cv::FileStorage::WRITE);
  ASSERT_TRUE(out.isOpened());
  out << "aruco_bc_nmarkers" << 2 << "aruco_bc_mInfoType" << 1 << "aruco_bc_markers"
      << "[";
  for (int m = 0; m < 2; ++m) {
    out << "{:"
        << "id" << 4 * m << "corners"
        << "[:";
    for (int c = 0; c < 4; ++c) {
      out << "[:" << 0.034 * m + (c == 1 || c == 2 ? 0.034 : 0.0) << (c >= 2 ? 0.034 : 0.0) << 0.0
          << "]";
    }
    out << "]"
        << "}";
  }
  out << "]";
}

class OpenCvFormat : public ::testing::TestWithParam<const char*> {};

TEST_P(OpenCvFormat, ReadsWhatFileStorageWrites) {
  fs::path calibration;
  fs::path board;
  write_with_opencv(GetParam(), calibration, board);
  const auto c = read_calibration(calibration);
  ASSERT_TRUE(c) << c.message();
  EXPECT_EQ(c.value().intrinsics.width, 640);
  EXPECT_EQ(c.value().intrinsics.height, 480);
  EXPECT_FLOAT_EQ(c.value().intrinsics.fx, 652.5f);
  EXPECT_FLOAT_EQ(c.value().intrinsics.fy, 650.75f);
  EXPECT_FLOAT_EQ(c.value().intrinsics.cx, 347.25f);
  EXPECT_FLOAT_EQ(c.value().intrinsics.cy, 199.5f);
  EXPECT_DOUBLE_EQ(c.value().distortion.k1, -0.4356);
  EXPECT_DOUBLE_EQ(c.value().distortion.p1, 1.47e-4);
  EXPECT_DOUBLE_EQ(c.value().distortion.k3, -0.13);
  const auto b = read_marker_board(board, 16);
  ASSERT_TRUE(b) << b.message();
  ASSERT_EQ(b.value().ids.size(), 2u);
  EXPECT_EQ(b.value().ids[1], 4);
  EXPECT_FLOAT_EQ(b.value().corners[1][2].x, 0.068f);
  EXPECT_FLOAT_EQ(b.value().corners[1][2].y, 0.034f);
}

INSTANTIATE_TEST_SUITE_P(Marker, OpenCvFormat, ::testing::Values(".yml", ".json", ".xml"));

TEST(MarkerFiles, FileStorageReadsWhatTheWriterWrites) {
  Calibration c;
  c.intrinsics = {612.125f, 611.5f, 320.25f, 239.75f, 640, 480};
  c.distortion = {0.125, -0.25, 1e-3, -2e-3, 0.0625};
  const fs::path file = scratch("written_calibration.yml");
  ASSERT_TRUE(write_calibration(c, file));
  cv::FileStorage in(file.string(), cv::FileStorage::READ);
  ASSERT_TRUE(in.isOpened());
  cv::Mat k;
  cv::Mat d;
  in["camera_matrix"] >> k;
  in["distortion_coefficients"] >> d;
  EXPECT_EQ(static_cast<int>(in["image_width"]), 640);
  ASSERT_EQ(k.rows, 3);
  EXPECT_DOUBLE_EQ(k.at<double>(0, 0), 612.125);
  EXPECT_DOUBLE_EQ(k.at<double>(1, 2), 239.75);
  ASSERT_EQ(d.total(), 5u);
  EXPECT_DOUBLE_EQ(d.at<double>(4), 0.0625);
  const auto back = read_calibration(file);
  ASSERT_TRUE(back) << back.message();
  EXPECT_EQ(back.value().intrinsics.cx, c.intrinsics.cx);
  EXPECT_EQ(back.value().distortion.p2, c.distortion.p2);

  MarkerBoard board;
  board.ids = {3, 7};
  board.corners = {{{{0, 0, 0}, {0.05f, 0, 0}, {0.05f, 0.05f, 0}, {0, 0.05f, 0}}},
                   {{{0.1f, 0, 0}, {0.15f, 0, 0}, {0.15f, 0.05f, 0}, {0.1f, 0.05f, 0}}}};
  const fs::path board_file = scratch("written_board.yml");
  ASSERT_TRUE(write_marker_board(board, board_file));
  cv::FileStorage board_in(board_file.string(), cv::FileStorage::READ);
  ASSERT_TRUE(board_in.isOpened());
  const cv::FileNode markers = board_in["aruco_bc_markers"];
  ASSERT_EQ(markers.size(), 2u);
  EXPECT_EQ(static_cast<int>(markers[1]["id"]), 7);
  EXPECT_FLOAT_EQ(static_cast<float>(markers[1]["corners"][2][0]), 0.15f);
  const auto board_back = read_marker_board(board_file, 16);
  ASSERT_TRUE(board_back) << board_back.message();
  EXPECT_EQ(board_back.value().corners, board.corners);
  EXPECT_FALSE(write_calibration(c, scratch("calibration.xml")));
}

TEST(MarkerFiles, ReadsHandWrittenYaml) {
  // Block lists and maps, comments, quoted keys, a tab-free indentation of four.
  const fs::path board = write_text("hand_board.yaml", R"(# a board drawn by hand
aruco_bc_mInfoType: 1   # metres
aruco_bc_markers:
- id: 5
  corners:
    - [0, 0, 0]
    - [0.04, 0, 0]
    - [0.04, 0.04, 0]
    - [0, 0.04, 0]
-   "id": 9
    corners: [[0.1, 0, 0], [0.14, 0, 0],
              [0.14, 0.04, 0], [0.1, 0.04, 0]]
)");
  const auto b = read_marker_board(board, 16);
  ASSERT_TRUE(b) << b.message();
  ASSERT_EQ(b.value().ids.size(), 2u);
  EXPECT_EQ(b.value().ids[1], 9);
  EXPECT_FLOAT_EQ(b.value().corners[1][2].x, 0.14f);

  const fs::path calibration = write_text("hand_calibration.yml",
                                          "%YAML 1.2\n---\n"
                                          "camera_matrix:\n"
                                          "  rows: 3\n  cols: 3\n"
                                          "  data: [500, 0, 320, 0, 500, 240, 0, 0, 1]\n"
                                          "image_width: 640\r\nimage_height: 480\r\n...\n");
  const auto c = read_calibration(calibration);
  ASSERT_TRUE(c) << c.message();
  EXPECT_EQ(c.value().intrinsics.fx, 500.0f);
  EXPECT_EQ(c.value().distortion.k1, 0.0);
}

TEST(MarkerFiles, BrokenTextSaysWhereAndWhat) {
  struct Case {
    const char* name;
    const char* text;
    const char* says;
  };
  const Case cases[] = {
      {"unclosed.yml", "camera_matrix: { rows: 3, cols: 3, data: [1, 2\n", "closing"},
      {"tab.yml", "camera_matrix:\n\trows: 3\n", "line 2: a tab"},
      {"twice.yml", "image_width: 1\nimage_width: 2\n", "appears twice"},
      {"indent.yml", "image_width: 1\n  image_height: 2\n", "line 2"},
      {"quote.yml", "image_width: \"640\n", "closing quote"},
      {"bad.json", "{ \"image_width\": 640,, }", "not valid JSON"},
      {"bad.xml", "<?xml version=\"1.0\"?>\n<opencv_storage>\n<a>1</b>\n</opencv_storage>",
       "line 3"},
      {"root.xml", "<other/>", "<opencv_storage>"},
      {"text_number.yml",
       "image_width: 640\nimage_height: 480\ncamera_matrix: {rows: 3, cols: 3,"
       " data: [a, 0, 1, 0, 1, 1, 0, 0, 1]}\n",
       "other than numbers"},
      {"scalar.yml", "just words\n", "no keys"},
  };
  for (const Case& k : cases) {
    const auto r = read_calibration(write_text(k.name, k.text));
    ASSERT_FALSE(r) << k.name;
    EXPECT_NE(r.message().find(k.name), std::string::npos) << r.message();
    EXPECT_NE(r.message().find(k.says), std::string::npos) << k.name << ": " << r.message();
  }
  const auto deep = read_calibration(write_text("deep.yml", "a: " + std::string(100000, '[')));
  ASSERT_FALSE(deep);
  EXPECT_NE(deep.message().find("nested too deeply"), std::string::npos) << deep.message();
  std::string nested = "<opencv_storage>";
  for (int i = 0; i < 100000; ++i) nested += "<a>";
  const auto deep_xml = read_calibration(write_text("deep.xml", nested));
  ASSERT_FALSE(deep_xml);
  EXPECT_NE(deep_xml.message().find("nested too deeply"), std::string::npos) << deep_xml.message();
}

}  // namespace
}  // namespace posable::ar
