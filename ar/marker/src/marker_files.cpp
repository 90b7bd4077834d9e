#include <ar/conventions.h>
#include <ar/marker_source.h>
#include <base/atomic_file.h>

#include <cmath>
#include <exception>
#include <fstream>
#include <iterator>
#include <opencv2/aruco/dictionary.hpp>
#include <opencv2/core.hpp>
#include <system_error>

namespace posable::ar {
namespace {

namespace fs = std::filesystem;

// FileStorage writes into memory in the format its file name's extension picks (.yml, .json,
// .xml); the text then goes to disk through the atomic writer.
std::string memory_name(const fs::path& file) {
  const std::string ext = file.extension().string();
  return ext.empty() ? std::string(".yml") : ext;
}

// A FileStorage text from disk, opened from memory after two checks OpenCV 4.6's parser lacks: a
// NUL byte sends it into an endless loop, and a matrix's own rows and cols size its allocation
// before its data is counted. Boards and calibrations are small text files.
constexpr std::uintmax_t max_storage_bytes = 1u << 20;

Status open_storage(const fs::path& file, const char* what, cv::FileStorage& storage) {
  const std::string name = file.string();
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return Status::failure(name + ": " + what + " not found");
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec || size > max_storage_bytes) {
    return Status::failure(name + ": larger than a " + what + " can be (1 MiB)");
  }
  std::ifstream in(file, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in && !in.eof()) return Status::failure(name + ": cannot be read");
  if (text.find('\0') != std::string::npos) {
    return Status::failure(name + ": holds a NUL byte (not a text " + what + ")");
  }
  // FileStorage picks the format from the text's first line in memory mode.
  storage.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  if (!storage.isOpened()) return Status::failure(name + ": not an OpenCV FileStorage file");
  return {};
}

// Reads an `!!opencv-matrix` node of at most `max_elements` numbers into `m` (left empty when the
// node is absent); the declared size must match the data before OpenCV allocates it.
Status read_matrix(const cv::FileNode& node, int max_elements, const std::string& at, cv::Mat& m) {
  if (node.empty()) return {};
  const cv::FileNode rows = node["rows"];
  const cv::FileNode cols = node["cols"];
  const cv::FileNode data = node["data"];
  if (!node.isMap() || !rows.isInt() || !cols.isInt() || !data.isSeq()) {
    return Status::failure(at + " is not a matrix (rows, cols, data)");
  }
  const long long r = static_cast<int>(rows);
  const long long c = static_cast<int>(cols);
  if (r <= 0 || c <= 0 || r * c > max_elements || static_cast<long long>(data.size()) != r * c) {
    return Status::failure(at + " must be a matrix of at most " + std::to_string(max_elements) +
                           " numbers whose data has rows x cols of them");
  }
  node >> m;
  return {};
}

}  // namespace

Result<MarkerBoard> read_marker_board(const fs::path& file, int dictionary) {
  using R = Result<MarkerBoard>;
  const std::string name = file.string();
  try {
    cv::FileStorage fs_in;
    if (Status opened = open_storage(file, "board file", fs_in); !opened.ok()) {
      return R::failure(opened.message());
    }
    const cv::FileNode markers = fs_in["aruco_bc_markers"];
    if (markers.empty() || !markers.isSeq()) {
      return R::failure(name + ": no \"aruco_bc_markers\" list (not an ArUco board layout)");
    }
    int info_type = 1;
    if (!fs_in["aruco_bc_mInfoType"].empty()) fs_in["aruco_bc_mInfoType"] >> info_type;
    if (info_type != 1) {
      return R::failure(name + ": the board layout is in pixels; a layout in metres is needed");
    }
    MarkerBoard board;
    board.dictionary = dictionary;
    for (auto it = markers.begin(); it != markers.end(); ++it) {
      const cv::FileNode m = *it;
      const std::string at = name + " marker " + std::to_string(board.ids.size());
      if (m["id"].empty() || !m["id"].isInt()) return R::failure(at + ": missing integer \"id\"");
      const cv::FileNode corners = m["corners"];
      if (!corners.isSeq() || corners.size() != 4) {
        return R::failure(at + ": \"corners\" must list 4 points");
      }
      std::array<glm::vec3, 4> c{};
      for (int i = 0; i < 4; ++i) {
        const cv::FileNode p = corners[i];
        if (!p.isSeq() || p.size() != 3) return R::failure(at + ": a corner must have x, y, z");
        for (int a = 0; a < 3; ++a) {
          if (!p[a].isReal() && !p[a].isInt()) return R::failure(at + ": corners must be numbers");
          c[static_cast<std::size_t>(i)][a] = static_cast<float>(static_cast<double>(p[a]));
        }
      }
      board.ids.push_back(static_cast<int>(m["id"]));
      board.corners.push_back(c);
    }
    if (board.ids.empty()) return R::failure(name + ": the board has no markers");
    const glm::vec3 e1 = board.corners[0][1] - board.corners[0][0];
    const glm::vec3 e2 = board.corners[0][3] - board.corners[0][0];
    if (glm::length(glm::cross(e1, e2)) < 1e-8f) {
      return R::failure(name + ": the first marker is degenerate");
    }
    return board;
  } catch (const cv::Exception& e) {
    return R::failure(name + ": cannot be parsed (" + e.msg + ")");
  } catch (const std::exception& e) {
    // FileStorage's parser also lets standard exceptions through (std::length_error on a
    // garbled string).
    return R::failure(name + ": cannot be parsed (" + e.what() + ")");
  }
}

Status write_marker_board(const MarkerBoard& board, const fs::path& file) {
  std::string text;
  try {
    cv::FileStorage out(memory_name(file), cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    if (!out.isOpened()) return Status::failure(file.string() + ": cannot be written");
    out << "aruco_bc_nmarkers" << static_cast<int>(board.ids.size());
    out << "aruco_bc_mInfoType" << 1;
    out << "aruco_bc_markers"
        << "[";
    for (std::size_t i = 0; i < board.ids.size(); ++i) {
      out << "{:"
          << "id" << board.ids[i] << "corners"
          << "[:";
      for (const glm::vec3& c : board.corners[i]) {
        out << "[:" << static_cast<double>(c.x) << static_cast<double>(c.y)
            << static_cast<double>(c.z) << "]";
      }
      out << "]"
          << "}";
    }
    out << "]";
    text = out.releaseAndGetString();
  } catch (const cv::Exception& e) {
    return Status::failure(file.string() + ": cannot be written (" + e.msg + ")");
  }
  return write_file_atomic(file, text);
}

int dictionary_from_name(const std::string& name) {
  static const std::pair<const char*, int> names[] = {
      {"DICT_4X4_50", cv::aruco::DICT_4X4_50},
      {"DICT_4X4_100", cv::aruco::DICT_4X4_100},
      {"DICT_4X4_250", cv::aruco::DICT_4X4_250},
      {"DICT_5X5_50", cv::aruco::DICT_5X5_50},
      {"DICT_5X5_100", cv::aruco::DICT_5X5_100},
      {"DICT_6X6_50", cv::aruco::DICT_6X6_50},
      {"DICT_6X6_250", cv::aruco::DICT_6X6_250},
      {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL},
  };
  for (const auto& [n, id] : names) {
    if (name == n) return id;
  }
  return -1;
}

glm::dmat4 board_to_world(const MarkerBoard& board) {
  // Corners run clockwise as printed, so (c3 - c0) x (c1 - c0) points out of the printed side.
  const std::array<glm::vec3, 4>& c = board.corners.front();
  const glm::dvec3 x = glm::normalize(glm::dvec3(c[1] - c[0]));
  const glm::dvec3 up =
      glm::normalize(glm::cross(glm::dvec3(c[3] - c[0]), glm::dvec3(c[1] - c[0])));
  const glm::dvec3 z = glm::cross(x, up);
  // Rows of the rotation are the world axes in board coordinates.
  const glm::dmat3 world_from_board = glm::transpose(glm::dmat3(x, up, z));
  glm::dvec3 centre(0.0);
  std::size_t n = 0;
  for (const auto& marker : board.corners) {
    for (const glm::vec3& p : marker) {
      centre += glm::dvec3(p);
      ++n;
    }
  }
  centre /= static_cast<double>(n);
  glm::dmat4 m(world_from_board);
  m[3] = glm::dvec4(-(world_from_board * centre), 1.0);
  return m;
}

Result<Calibration> read_calibration(const fs::path& file) {
  using R = Result<Calibration>;
  const std::string name = file.string();
  try {
    cv::FileStorage in;
    if (Status opened = open_storage(file, "calibration file", in); !opened.ok()) {
      return R::failure(opened.message());
    }
    cv::Mat k;
    cv::Mat d;
    int width = 0;
    int height = 0;
    if (Status read = read_matrix(in["camera_matrix"], 9, name + ": \"camera_matrix\"", k);
        !read.ok()) {
      return R::failure(read.message());
    }
    if (Status read = read_matrix(in["distortion_coefficients"], 14,
                                  name + ": \"distortion_coefficients\"", d);
        !read.ok()) {
      return R::failure(read.message());
    }
    in["image_width"] >> width;
    in["image_height"] >> height;
    if (k.empty() || k.rows != 3 || k.cols != 3) {
      return R::failure(name + ": missing a 3x3 \"camera_matrix\"");
    }
    if (width <= 0 || height <= 0) {
      return R::failure(name + ": missing \"image_width\" / \"image_height\"");
    }
    k.convertTo(k, CV_64F);
    Calibration c;
    c.intrinsics = {static_cast<float>(k.at<double>(0, 0)),
                    static_cast<float>(k.at<double>(1, 1)),
                    static_cast<float>(k.at<double>(0, 2)),
                    static_cast<float>(k.at<double>(1, 2)),
                    width,
                    height};
    if (!(c.intrinsics.fx > 0.0f && c.intrinsics.fy > 0.0f) || !std::isfinite(c.intrinsics.cx) ||
        !std::isfinite(c.intrinsics.cy)) {
      return R::failure(name + ": the camera matrix has no positive focal lengths");
    }
    if (!d.empty()) {
      d.convertTo(d, CV_64F);
      d = d.reshape(1, 1);
      if (d.cols != 4 && d.cols != 5 && d.cols != 8) {
        return R::failure(name + ": \"distortion_coefficients\" must hold 4, 5 or 8 numbers");
      }
      if (d.cols == 8 &&
          (d.at<double>(5) != 0.0 || d.at<double>(6) != 0.0 || d.at<double>(7) != 0.0)) {
        return R::failure(name + ": the rational distortion model (k4..k6) is not supported");
      }
      c.distortion = {d.at<double>(0), d.at<double>(1), d.at<double>(2), d.at<double>(3),
                      d.cols > 4 ? d.at<double>(4) : 0.0};
    }
    return c;
  } catch (const cv::Exception& e) {
    return R::failure(name + ": cannot be parsed (" + e.msg + ")");
  } catch (const std::exception& e) {
    // FileStorage's parser also lets standard exceptions through (std::length_error on a
    // garbled string).
    return R::failure(name + ": cannot be parsed (" + e.what() + ")");
  }
}

Status write_calibration(const Calibration& c, const fs::path& file) {
  std::string text;
  try {
    cv::FileStorage out(memory_name(file), cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    if (!out.isOpened()) return Status::failure(file.string() + ": cannot be written");
    const camera::Intrinsics& k = c.intrinsics;
    out << "image_width" << k.width << "image_height" << k.height;
    out << "camera_matrix" << cv::Mat(cv::Matx33d(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1));
    out << "distortion_coefficients"
        << cv::Mat(cv::Matx<double, 1, 5>(c.distortion.k1, c.distortion.k2, c.distortion.p1,
                                          c.distortion.p2, c.distortion.k3));
    text = out.releaseAndGetString();
  } catch (const cv::Exception& e) {
    return Status::failure(file.string() + ": cannot be written (" + e.msg + ")");
  }
  return write_file_atomic(file, text);
}

}  // namespace posable::ar
