#include <ar/session.h>

#include <fast_float/fast_float.h>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <system_error>

namespace posable::ar {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Thrown inside this file only, turned into a Result before returning.
struct FormatError {
  std::string message;
};

[[noreturn]] void fail(const std::string& message) { throw FormatError{message}; }

double number(const json& object, const char* key, const std::string& where) {
  const auto it = object.find(key);
  if (it == object.end()) fail(where + ": missing \"" + key + "\"");
  if (!it->is_number()) fail(where + ": \"" + key + "\" must be a number");
  const double v = it->get<double>();
  if (!std::isfinite(v)) fail(where + ": \"" + key + "\" is not finite");
  return v;
}

double number_or(const json& object, const char* key, double fallback, const std::string& where) {
  return object.contains(key) ? number(object, key, where) : fallback;
}

std::string format_number(double v, const char* format) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, v);
  return buf;
}

// A number that is an int: whole, and in an int's range (a cast of any other is undefined).
int whole_number(double v, const char* key, const std::string& where) {
  if (v != std::floor(v) || v < std::numeric_limits<int>::min() ||
      v > std::numeric_limits<int>::max()) {
    fail(where + ": \"" + key + "\" must be a whole number from " +
         std::to_string(std::numeric_limits<int>::min()) + " to " +
         std::to_string(std::numeric_limits<int>::max()));
  }
  return static_cast<int>(v);
}

std::string text_or(const json& object, const char* key, const std::string& fallback,
                    const std::string& where) {
  const auto it = object.find(key);
  if (it == object.end()) return fallback;
  if (!it->is_string()) fail(where + ": \"" + key + "\" must be a string");
  return it->get<std::string>();
}

const json& object_at(const json& object, const char* key, const std::string& where) {
  const auto it = object.find(key);
  if (it == object.end()) fail(where + ": missing \"" + key + "\"");
  if (!it->is_object()) fail(where + ": \"" + key + "\" must be an object");
  return *it;
}

std::vector<double> numbers(const json& object, const char* key, std::size_t count,
                            const std::string& where) {
  const auto it = object.find(key);
  if (it == object.end()) fail(where + ": missing \"" + key + "\"");
  if (!it->is_array() || it->size() != count) {
    fail(where + ": \"" + key + "\" must be an array of " + std::to_string(count) + " numbers");
  }
  std::vector<double> v;
  for (const json& x : *it) {
    if (!x.is_number() || !std::isfinite(x.get<double>())) {
      fail(where + ": \"" + key + "\" must hold finite numbers");
    }
    v.push_back(x.get<double>());
  }
  return v;
}

// Relative paths inside the session folder only: a session must not reach outside itself.
std::string relative_path(const json& object, const char* key, const std::string& where) {
  std::string p = text_or(object, key, "", where);
  const fs::path path(p);
  if (p.empty()) fail(where + ": \"" + key + "\" is empty");
  if (path.is_absolute()) fail(where + ": \"" + key + "\" must be relative to the session folder");
  for (const auto& part : path) {
    if (part == "..") fail(where + ": \"" + key + "\" must stay inside the session folder");
  }
  return p;
}

SessionDescription parse(const json& j, const std::string& where) {
  if (!j.is_object()) fail(where + ": the top level must be an object");
  if (text_or(j, "format", "", where) != "posable-session") {
    fail(where + ": \"format\" must be \"posable-session\"");
  }
  SessionDescription d;
  const double version = number(j, "version", where);
  if (version != 1) {
    fail(where + ": version " + format_number(version, "%.17g") + " is not supported (expected 1)");
  }
  d.version = 1;

  const json& image = object_at(j, "image", where);
  const double width = number(image, "width", where + " image");
  const double height = number(image, "height", where + " image");
  if (width < 1 || height < 1 || width > 16384 || height > 16384 || width != std::floor(width) ||
      height != std::floor(height)) {
    fail(where + ": image size must be whole pixels between 1 and 16384");
  }
  d.intrinsics.width = static_cast<int>(width);
  d.intrinsics.height = static_cast<int>(height);

  const json& k = object_at(j, "intrinsics", where);
  d.intrinsics.fx = static_cast<float>(number(k, "fx", where + " intrinsics"));
  d.intrinsics.fy = static_cast<float>(number(k, "fy", where + " intrinsics"));
  d.intrinsics.cx = static_cast<float>(number(k, "cx", where + " intrinsics"));
  d.intrinsics.cy = static_cast<float>(number(k, "cy", where + " intrinsics"));
  if (d.intrinsics.fx <= 0.0f || d.intrinsics.fy <= 0.0f) {
    fail(where + ": intrinsics fx and fy must be positive");
  }
  if (d.intrinsics.cx < 0.0f || d.intrinsics.cx > static_cast<float>(width) ||
      d.intrinsics.cy < 0.0f || d.intrinsics.cy > static_cast<float>(height)) {
    fail(where + ": principal point (cx, cy) must lie inside the image");
  }

  if (j.contains("distortion")) {
    const json& dist = object_at(j, "distortion", where);
    if (text_or(dist, "model", "opencv", where) != "opencv") {
      fail(where + ": distortion \"model\" must be \"opencv\"");
    }
    const auto c = numbers(dist, "coefficients", 5, where + " distortion");
    d.distortion = {c[0], c[1], c[2], c[3], c[4]};
  }

  if (j.contains("conventions")) {
    const json& conv = object_at(j, "conventions", where);
    if (text_or(conv, "world", "y_up_metres", where) != "y_up_metres" ||
        text_or(conv, "pose", "camera_to_world", where) != "camera_to_world" ||
        text_or(conv, "image", "top_left_y_down", where) != "top_left_y_down") {
      fail(where +
           ": \"conventions\" must be world y_up_metres, pose camera_to_world, image "
           "top_left_y_down (convert other data when writing the session)");
    }
  }

  d.fps = number_or(j, "fps", 30.0, where);
  if (!(d.fps > 0.0 && d.fps <= 1000.0)) fail(where + ": \"fps\" must be in (0, 1000]");
  d.start_time = number_or(j, "start_time", 0.0, where);

  const json& frames = object_at(j, "frames", where);
  if (frames.contains("video") == frames.contains("images")) {
    fail(where + ": \"frames\" must name either a \"video\" or an \"images\" folder");
  }
  if (frames.contains("video")) d.video = relative_path(frames, "video", where + " frames");
  if (frames.contains("images")) d.images = relative_path(frames, "images", where + " frames");
  if (frames.contains("times")) d.frame_times = relative_path(frames, "times", where + " frames");

  const json& poses = object_at(j, "poses", where);
  d.poses = relative_path(poses, "file", where + " poses");
  const std::string format = text_or(poses, "format", "posable", where);
  if (format != "posable" && format != "tum") {
    fail(where + ": poses \"format\" must be \"posable\" or \"tum\"");
  }
  const std::string axes = text_or(poses, "camera_axes", format == "tum" ? "opencv" : "gl", where);
  if (axes != "gl" && axes != "opencv")
    fail(where + ": poses \"camera_axes\" must be gl or opencv");
  d.pose_camera_axes = axes == "gl" ? CameraAxes::Gl : CameraAxes::OpenCv;
  const std::string world = text_or(poses, "world_axes", format == "tum" ? "z_up" : "y_up", where);
  if (world != "y_up" && world != "z_up")
    fail(where + ": poses \"world_axes\" must be y_up or z_up");
  d.pose_world_axes = world == "y_up" ? WorldAxes::YUp : WorldAxes::ZUp;
  d.max_pose_gap = number_or(poses, "max_gap", 0.0, where);
  if (d.max_pose_gap < 0.0) fail(where + ": poses \"max_gap\" must not be negative");

  if (j.contains("planes")) {
    if (!j["planes"].is_array()) fail(where + ": \"planes\" must be an array");
    for (const json& p : j["planes"]) {
      if (!p.is_object()) fail(where + ": each plane must be an object");
      Plane plane;
      plane.id = whole_number(number_or(p, "id", static_cast<double>(d.planes.size()), where), "id",
                              where + " plane");
      const auto c = numbers(p, "center", 3, where + " plane");
      const auto q = numbers(p, "rotation", 4, where + " plane");
      const auto e = numbers(p, "extent", 2, where + " plane");
      const glm::dquat rot(q[3], q[0], q[1], q[2]);
      if (glm::length(rot) < 0.5) fail(where + ": plane \"rotation\" is not a unit quaternion");
      if (e[0] < 0.0 || e[1] < 0.0) fail(where + ": plane \"extent\" must not be negative");
      plane.center_to_world = glm::mat4(pose_from({c[0], c[1], c[2]}, rot));
      plane.extent = {static_cast<float>(e[0]), static_cast<float>(e[1])};
      d.planes.push_back(plane);
    }
  }

  if (j.contains("light")) {
    const json& light = object_at(j, "light", where);
    d.light.valid = true;
    d.light.ambient_intensity = static_cast<float>(number(light, "ambient_intensity", where));
    const auto c = numbers(light, "color", 3, where + " light");
    d.light.color = {static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2])};
    if (d.light.ambient_intensity < 0.0f) fail(where + ": light intensity must not be negative");
  }
  return d;
}

std::string read_text(const fs::path& file, std::size_t limit) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) fail(file.string() + ": file not found");
  const auto size = fs::file_size(file, ec);
  if (ec) fail(file.string() + ": cannot read (" + ec.message() + ")");
  if (size > limit) fail(file.string() + ": file too large (" + std::to_string(size) + " bytes)");
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(file.string() + ": cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Splits a line into whitespace-separated fields.
std::vector<std::string_view> fields(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == ',')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != ',') ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

// fast_float rather than std::from_chars, which the libc++ of the phone toolchains lacks for
// floating point; it is as exact and as deaf to the locale.
bool parse_double(std::string_view s, double& v) {
  const auto r = fast_float::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(v);
}

// Calls `per_line(line_number, fields)` for each non-empty, non-comment line.
template <class F>
void for_each_line(const std::string& text, F per_line) {
  std::size_t start = 0;
  int line_number = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    ++line_number;
    std::string_view line(text.data() + start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const auto f = fields(line);
    if (!f.empty() && f[0][0] != '#') per_line(line_number, f);
    start = end + 1;
  }
}

}  // namespace

Result<SessionDescription> read_session_description(const fs::path& folder) {
  const fs::path file = folder / "session.json";
  try {
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) fail(folder.string() + ": not a session folder");
    const std::string text = read_text(file, 16u << 20);
    json j = json::parse(text, nullptr, false);
    if (j.is_discarded()) fail(file.string() + ": not valid JSON");
    return parse(j, file.string());
  } catch (const FormatError& e) {
    return Result<SessionDescription>::failure(e.message);
  } catch (const std::exception& e) {
    return Result<SessionDescription>::failure(file.string() + ": " + e.what());
  }
}

std::string session_json(const SessionDescription& d) {
  json j;
  j["format"] = "posable-session";
  j["version"] = 1;
  j["conventions"] = {
      {"world", "y_up_metres"}, {"pose", "camera_to_world"}, {"image", "top_left_y_down"}};
  j["image"] = {{"width", d.intrinsics.width}, {"height", d.intrinsics.height}};
  j["intrinsics"] = {{"fx", d.intrinsics.fx},
                     {"fy", d.intrinsics.fy},
                     {"cx", d.intrinsics.cx},
                     {"cy", d.intrinsics.cy}};
  j["distortion"] = {
      {"model", "opencv"},
      {"coefficients",
       {d.distortion.k1, d.distortion.k2, d.distortion.p1, d.distortion.p2, d.distortion.k3}}};
  j["fps"] = d.fps;
  j["start_time"] = d.start_time;
  json frames;
  if (!d.video.empty()) frames["video"] = d.video;
  if (!d.images.empty()) frames["images"] = d.images;
  if (!d.frame_times.empty()) frames["times"] = d.frame_times;
  j["frames"] = frames;
  json poses = {{"file", d.poses},
                {"format", "posable"},
                {"camera_axes", d.pose_camera_axes == CameraAxes::Gl ? "gl" : "opencv"},
                {"world_axes", d.pose_world_axes == WorldAxes::YUp ? "y_up" : "z_up"}};
  if (d.max_pose_gap > 0.0) poses["max_gap"] = d.max_pose_gap;
  j["poses"] = poses;
  json planes = json::array();
  for (const Plane& p : d.planes) {
    const glm::dmat4 m(p.center_to_world);
    const glm::dvec3 c = translation_of(m);
    const glm::dquat q = rotation_of(m);
    planes.push_back({{"id", p.id},
                      {"center", {c.x, c.y, c.z}},
                      {"rotation", {q.x, q.y, q.z, q.w}},
                      {"extent", {p.extent.x, p.extent.y}}});
  }
  j["planes"] = planes;
  if (d.light.valid) {
    j["light"] = {{"ambient_intensity", d.light.ambient_intensity},
                  {"color", {d.light.color.x, d.light.color.y, d.light.color.z}}};
  }
  return j.dump(2) + "\n";
}

Result<std::vector<TimedPose>> read_pose_file(const fs::path& file, CameraAxes axes,
                                              WorldAxes world) {
  try {
    const std::string text = read_text(file, 512u << 20);
    std::vector<TimedPose> poses;
    const std::string name = file.string();
    for_each_line(text, [&](int line, const std::vector<std::string_view>& f) {
      const std::string at = name + " line " + std::to_string(line);
      if (f.size() != 8) {
        fail(at + ": expected 8 numbers (timestamp tx ty tz qx qy qz qw), found " +
             std::to_string(f.size()));
      }
      double v[8];
      for (int i = 0; i < 8; ++i) {
        if (!parse_double(f[static_cast<std::size_t>(i)], v[i])) {
          fail(at + ": \"" + std::string(f[static_cast<std::size_t>(i)]) + "\" is not a number");
        }
      }
      const glm::dvec3 t(v[1], v[2], v[3]);
      const glm::dquat q(v[7], v[4], v[5], v[6]);
      const double norm = glm::length(q);
      if (norm < 0.9 || norm > 1.1) fail(at + ": the quaternion is not of unit length");
      if (!poses.empty() && v[0] <= poses.back().timestamp) {
        fail(at + ": timestamp " + format_number(v[0], "%.6f") +
             " is not after the previous one (" + format_number(poses.back().timestamp, "%.6f") +
             ")");
      }
      const glm::dmat4 pose =
          axes == CameraAxes::OpenCv
              ? tum_to_session(t, q, world)
              : (world == WorldAxes::ZUp ? z_up_to_y_up() : glm::dmat4(1.0)) * pose_from(t, q);
      poses.push_back({v[0], pose});
    });
    if (poses.empty()) fail(name + ": no poses in the file");
    return poses;
  } catch (const FormatError& e) {
    return Result<std::vector<TimedPose>>::failure(e.message);
  } catch (const std::exception& e) {
    return Result<std::vector<TimedPose>>::failure(file.string() + ": " + e.what());
  }
}

std::string pose_file_text(const std::vector<TimedPose>& poses, CameraAxes axes, WorldAxes world) {
  std::string out = "# timestamp tx ty tz qx qy qz qw (camera-to-world, camera axes ";
  out += axes == CameraAxes::Gl ? "gl" : "opencv";
  out += world == WorldAxes::YUp ? ", world +Y up, metres)\n" : ", world +Z up, metres)\n";
  for (const TimedPose& p : poses) {
    glm::dvec3 t;
    glm::dquat q;
    if (axes == CameraAxes::OpenCv) {
      session_to_tum(p.camera_to_world, world, t, q);
    } else {
      const glm::dmat4 m = world == WorldAxes::ZUp
                               ? glm::transpose(z_up_to_y_up()) * p.camera_to_world
                               : p.camera_to_world;
      t = translation_of(m);
      q = rotation_of(m);
    }
    out += format_number(p.timestamp, "%.6f");
    for (const double v : {t.x, t.y, t.z, q.x, q.y, q.z, q.w}) {
      out += ' ';
      out += format_number(v, "%.9g");
    }
    out += '\n';
  }
  return out;
}

Result<std::vector<FrameTime>> read_frame_times(const fs::path& file) {
  try {
    const std::string text = read_text(file, 256u << 20);
    std::vector<FrameTime> times;
    const std::string name = file.string();
    for_each_line(text, [&](int line, const std::vector<std::string_view>& f) {
      const std::string at = name + " line " + std::to_string(line);
      if (f.size() > 2) fail(at + ": expected `timestamp` or `timestamp filename`");
      FrameTime t;
      if (!parse_double(f[0], t.timestamp)) fail(at + ": the timestamp is not a number");
      if (f.size() == 2) t.name = std::string(f[1]);
      if (!times.empty() && t.timestamp <= times.back().timestamp) {
        fail(at + ": timestamps must increase");
      }
      times.push_back(std::move(t));
    });
    if (times.empty()) fail(name + ": no frame times in the file");
    return times;
  } catch (const FormatError& e) {
    return Result<std::vector<FrameTime>>::failure(e.message);
  } catch (const std::exception& e) {
    return Result<std::vector<FrameTime>>::failure(file.string() + ": " + e.what());
  }
}

}  // namespace posable::ar
