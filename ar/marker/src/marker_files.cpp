#include <ar/conventions.h>
#include <ar/marker_source.h>
#include <base/atomic_file.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <opencv2/aruco/dictionary.hpp>
#include <system_error>

#include "storage_text.h"

namespace posable::ar {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Boards and calibrations are small text files, read whole and parsed without OpenCV
// (storage_text.h).
constexpr std::uintmax_t max_storage_bytes = 1u << 20;

Result<json> read_storage(const fs::path& file, const char* what) {
  using R = Result<json>;
  const std::string name = file.string();
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return R::failure(name + ": " + what + " not found");
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec || size > max_storage_bytes) {
    return R::failure(name + ": larger than a " + what + " can be (1 MiB)");
  }
  std::ifstream in(file, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in && !in.eof()) return R::failure(name + ": cannot be read");
  if (text.find('\0') != std::string::npos) {
    return R::failure(name + ": holds a NUL byte (not a text " + what + ")");
  }
  Result<json> parsed = detail::parse_storage_text(text);
  if (!parsed) return R::failure(name + ": cannot be parsed (" + parsed.message() + ")");
  if (!parsed.value().is_object()) {
    return R::failure(name + ": not an OpenCV FileStorage " + what + " (no keys)");
  }
  return parsed;
}

const json* field(const json& map, const char* key) {
  const auto it = map.find(key);
  return it == map.end() || it->is_null() ? nullptr : &*it;
}

bool read_int(const json& map, const char* key, int& value) {
  const json* f = field(map, key);
  if (f == nullptr || !f->is_number_integer()) return false;
  const auto v = f->get<long long>();
  if (v < -2147483647LL || v > 2147483647LL) return false;
  value = static_cast<int>(v);
  return true;
}

// A matrix as FileStorage writes it (a map of rows, cols and data; dt and a tag are ignored), of
// at most `max_elements` numbers, into `m` row by row; `m` is left empty when `key` is absent.
Status read_matrix(const json& root, const char* key, int max_elements, const std::string& at,
                   std::vector<double>& m) {
  const json* node = field(root, key);
  if (node == nullptr) return {};
  int rows = 0;
  int cols = 0;
  const json* data = node->is_object() ? field(*node, "data") : nullptr;
  if (!node->is_object() || !read_int(*node, "rows", rows) || !read_int(*node, "cols", cols) ||
      data == nullptr) {
    return Status::failure(at + " is not a matrix (rows, cols, data)");
  }
  // FileStorage's XML writes a matrix of one number as that number.
  const std::size_t count = data->is_array() ? data->size() : 1;
  if (rows <= 0 || cols <= 0 || static_cast<long long>(rows) * cols > max_elements ||
      static_cast<long long>(count) != static_cast<long long>(rows) * cols) {
    return Status::failure(at + " must be a matrix of at most " + std::to_string(max_elements) +
                           " numbers whose data has rows x cols of them");
  }
  m.clear();
  for (std::size_t i = 0; i < count; ++i) {
    const json& x = data->is_array() ? (*data)[i] : *data;
    if (!x.is_number()) return Status::failure(at + " holds something other than numbers");
    m.push_back(x.get<double>());
  }
  return {};
}

// A number as text that reads back to the same double, in the C locale's spelling.
std::string number_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  std::string out(text);
  if (out.find_first_of(".eEn") == std::string::npos) out += '.';  // "1." as FileStorage writes
  return out;
}

// The text of a matrix in FileStorage's YAML layout, under `key`.
std::string yaml_matrix(const char* key, int rows, int cols, const double* data) {
  std::string out = std::string(key) + ": !!opencv-matrix\n   rows: " + std::to_string(rows) +
                    "\n   cols: " + std::to_string(cols) + "\n   dt: d\n   data: [";
  for (int i = 0; i < rows * cols; ++i) out += (i ? ", " : " ") + number_text(data[i]);
  return out + " ]\n";
}

// Boards and calibrations are written as YAML whatever the name; another extension would make
// FileStorage read them as XML or JSON.
Status check_yaml_name(const fs::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".yml" || ext == ".yaml") return {};
  return Status::failure(file.string() + ": is written as YAML, so its name must end in .yml");
}

}  // namespace

Result<MarkerBoard> read_marker_board(const fs::path& file, int dictionary) {
  using R = Result<MarkerBoard>;
  const std::string name = file.string();
  Result<json> storage = read_storage(file, "board file");
  if (!storage) return R::failure(storage.message());
  const json& root = storage.value();
  const json* markers = field(root, "aruco_bc_markers");
  if (markers == nullptr || !markers->is_array()) {
    return R::failure(name + ": no \"aruco_bc_markers\" list (not an ArUco board layout)");
  }
  int info_type = 1;
  if (field(root, "aruco_bc_mInfoType") != nullptr &&
      !read_int(root, "aruco_bc_mInfoType", info_type)) {
    return R::failure(name + ": \"aruco_bc_mInfoType\" must be an integer");
  }
  if (info_type != 1) {
    return R::failure(name + ": the board layout is in pixels; a layout in metres is needed");
  }
  MarkerBoard board;
  board.dictionary = dictionary;
  for (const json& m : *markers) {
    const std::string at = name + " marker " + std::to_string(board.ids.size());
    int id = 0;
    if (!m.is_object() || !read_int(m, "id", id))
      return R::failure(at + ": missing integer \"id\"");
    const json* corners = field(m, "corners");
    if (corners == nullptr || !corners->is_array() || corners->size() != 4) {
      return R::failure(at + ": \"corners\" must list 4 points");
    }
    std::array<glm::vec3, 4> c{};
    for (std::size_t i = 0; i < 4; ++i) {
      const json& p = (*corners)[i];
      if (!p.is_array() || p.size() != 3) return R::failure(at + ": a corner must have x, y, z");
      for (std::size_t a = 0; a < 3; ++a) {
        if (!p[a].is_number()) return R::failure(at + ": corners must be numbers");
        const double v = p[a].get<double>();
        if (!std::isfinite(v)) return R::failure(at + ": corners must be finite numbers");
        c[i][static_cast<int>(a)] = static_cast<float>(v);
      }
    }
    board.ids.push_back(id);
    board.corners.push_back(c);
  }
  if (board.ids.empty()) return R::failure(name + ": the board has no markers");
  const glm::vec3 e1 = board.corners[0][1] - board.corners[0][0];
  const glm::vec3 e2 = board.corners[0][3] - board.corners[0][0];
  if (glm::length(glm::cross(e1, e2)) < 1e-8f) {
    return R::failure(name + ": the first marker is degenerate");
  }
  return board;
}

Status write_marker_board(const MarkerBoard& board, const fs::path& file) {
  if (Status named = check_yaml_name(file); !named) return named;
  std::string text = "%YAML:1.0\n---\naruco_bc_nmarkers: " + std::to_string(board.ids.size()) +
                     "\naruco_bc_mInfoType: 1\naruco_bc_markers:\n";
  for (std::size_t i = 0; i < board.ids.size(); ++i) {
    text += "   - { id:" + std::to_string(board.ids[i]) + ", corners:[";
    for (std::size_t k = 0; k < 4; ++k) {
      const glm::vec3& c = board.corners[i][k];
      text += std::string(k ? ", " : " ") + "[ " + number_text(c.x) + ", " + number_text(c.y) +
              ", " + number_text(c.z) + " ]";
    }
    text += " ] }\n";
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
  Result<json> storage = read_storage(file, "calibration file");
  if (!storage) return R::failure(storage.message());
  const json& root = storage.value();
  std::vector<double> k;
  std::vector<double> d;
  if (Status read = read_matrix(root, "camera_matrix", 9, name + ": \"camera_matrix\"", k);
      !read.ok()) {
    return R::failure(read.message());
  }
  if (Status read = read_matrix(root, "distortion_coefficients", 14,
                                name + ": \"distortion_coefficients\"", d);
      !read.ok()) {
    return R::failure(read.message());
  }
  int width = 0;
  int height = 0;
  if (k.size() != 9) return R::failure(name + ": missing a 3x3 \"camera_matrix\"");
  if (!read_int(root, "image_width", width) || !read_int(root, "image_height", height) ||
      width <= 0 || height <= 0) {
    return R::failure(name + ": missing \"image_width\" / \"image_height\"");
  }
  Calibration c;
  c.intrinsics = {static_cast<float>(k[0]),
                  static_cast<float>(k[4]),
                  static_cast<float>(k[2]),
                  static_cast<float>(k[5]),
                  width,
                  height};
  if (!(c.intrinsics.fx > 0.0f && c.intrinsics.fy > 0.0f) || !std::isfinite(c.intrinsics.fx) ||
      !std::isfinite(c.intrinsics.fy) || !std::isfinite(c.intrinsics.cx) ||
      !std::isfinite(c.intrinsics.cy)) {
    return R::failure(name + ": the camera matrix has no positive focal lengths");
  }
  if (!d.empty()) {
    if (d.size() != 4 && d.size() != 5 && d.size() != 8) {
      return R::failure(name + ": \"distortion_coefficients\" must hold 4, 5 or 8 numbers");
    }
    if (d.size() == 8 && (d[5] != 0.0 || d[6] != 0.0 || d[7] != 0.0)) {
      return R::failure(name + ": the rational distortion model (k4..k6) is not supported");
    }
    for (double x : d) {
      if (!std::isfinite(x)) return R::failure(name + ": the distortion must be finite numbers");
    }
    c.distortion = {d[0], d[1], d[2], d[3], d.size() > 4 ? d[4] : 0.0};
  }
  return c;
}

Status write_calibration(const Calibration& c, const fs::path& file) {
  if (Status named = check_yaml_name(file); !named) return named;
  const camera::Intrinsics& k = c.intrinsics;
  const double matrix[9] = {k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0};
  const double distortion[5] = {c.distortion.k1, c.distortion.k2, c.distortion.p1, c.distortion.p2,
                                c.distortion.k3};
  const std::string text = "%YAML:1.0\n---\nimage_width: " + std::to_string(k.width) +
                           "\nimage_height: " + std::to_string(k.height) + "\n" +
                           yaml_matrix("camera_matrix", 3, 3, matrix) +
                           yaml_matrix("distortion_coefficients", 1, 5, distortion);
  return write_file_atomic(file, text);
}

}  // namespace posable::ar
