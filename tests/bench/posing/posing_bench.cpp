// Times a touch move through posing to an updated joint palette (scene::skinning_palette) on a
// 100-joint rig: translate, rotate and two-finger twist drags, each with its palette. Prints the
// median over repeated runs of the mean time per move. Target: <= 100 us (0.1 ms) per move.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <camera/camera.h>
#include <posing/joint_drag.h>
#include <posing/pose_editor.h>
#include <scene/pose.h>

namespace {

using namespace posable;

// A spine of 20 joints with four 20-joint limbs hanging off it: 100 joints, some deep chains.
scene::Skeleton hundred_joint_rig() {
  scene::Skeleton s;
  for (int i = 0; i < 20; ++i) {
    s.joints.push_back({"spine", i - 1, {0.0f, 0.01f * static_cast<float>(i), 0.0f}, 0.004f});
  }
  for (int limb = 0; limb < 4; ++limb) {
    const int attach = 5 + 4 * limb;
    const float side = limb % 2 == 0 ? 1.0f : -1.0f;
    int parent = attach;
    for (int i = 1; i <= 20; ++i) {
      const glm::vec3 at = s.joints[static_cast<std::size_t>(attach)].rest_position +
                           glm::vec3(side * 0.008f * static_cast<float>(i), 0.0f, 0.0f);
      s.joints.push_back({"limb", parent, at, 0.004f});
      parent = static_cast<int>(s.joints.size()) - 1;
    }
  }
  return s;
}

camera::Camera phone_camera() {
  camera::Camera c;
  c.camera_to_world = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.1f, 0.5f));
  c.intrinsics = {1400.0f, 1400.0f, 959.5f, 539.5f, 1920, 1080};
  c.display = {{1170, 2532}, 90};
  c.pixels_per_mm = 18.0f;
  return c;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Row {
  std::string name;
  double median_us;
  double best_us;
};

using Clock = std::chrono::steady_clock;
constexpr int runs = 31;
constexpr int moves_per_run = 400;

// Calls move(i) moves_per_run times per run; each sample is one run's mean time per move, and
// the row reports the median and the best of the runs.
template <typename Move>
Row time_moves(const std::string& name, Move&& move) {
  std::vector<double> samples;
  for (int run = 0; run < runs; ++run) {
    const auto t0 = Clock::now();
    for (int i = 0; i < moves_per_run; ++i) move(i);
    const auto t1 = Clock::now();
    samples.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count() / moves_per_run);
  }
  return {name, median(samples), *std::min_element(samples.begin(), samples.end())};
}

glm::vec2 circle(const glm::vec2& centre, float radius, int i) {
  const float a = 0.05f * static_cast<float>(i);
  return centre + radius * glm::vec2(std::cos(a), -std::sin(a));
}

}  // namespace

int main() {
  const scene::Skeleton rig = hundred_joint_rig();
  const posing::GestureView view{phone_camera(), glm::mat4(1.0f), true};
  const int joint = 25;  // the second joint of the first limb: a 19-joint subtree follows it
  std::vector<Row> rows;
  float sink = 0.0f;

  for (const posing::DragMode mode : {posing::DragMode::Translate, posing::DragMode::Rotate}) {
    posing::PoseEditor editor;
    if (const std::string error = editor.set_rig(rig, scene::rest_pose(rig)); !error.empty()) {
      std::fprintf(stderr, "posing_bench: %s\n", error.c_str());
      return 1;
    }
    editor.set_mode(mode);
    const glm::vec2 at(camera::project_to_view(
        view.camera, posing::joint_world_position(editor.globals(), glm::mat4(1.0f), joint)));
    editor.touch({1, posing::TouchPhase::Began, at, 0.0}, view);
    if (editor.selected() != joint) {
      std::fprintf(stderr, "posing_bench: the touch did not pick joint %d\n", joint);
      return 1;
    }
    rows.push_back(time_moves(
        mode == posing::DragMode::Translate ? "touch move, translate" : "touch move, rotate",
        [&](int i) {
          editor.touch({1, posing::TouchPhase::Moved, circle(at, 60.0f, i), 0.0}, view);
          sink += editor.palette()[39][3].x;
        }));
    // The finger at rest while the device moves: one frame of push/pull.
    if (mode == posing::DragMode::Translate) {
      rows.push_back(time_moves("frame, push/pull", [&](int i) {
        posing::GestureView moved = view;
        moved.camera.camera_to_world[3].z += 0.0001f * static_cast<float>(i % 50);
        editor.frame(moved);
        sink += editor.palette()[39][3].x;
      }));
    }
  }

  {
    posing::PoseEditor editor;
    (void)editor.set_rig(rig, scene::rest_pose(rig));
    const glm::vec2 at(camera::project_to_view(
        view.camera, posing::joint_world_position(editor.globals(), glm::mat4(1.0f), joint)));
    editor.touch({1, posing::TouchPhase::Began, at, 0.0}, view);
    editor.touch({2, posing::TouchPhase::Began, at + glm::vec2(200.0f, 0.0f), 0.0}, view);
    rows.push_back(time_moves("touch move, twist", [&](int i) {
      editor.touch({2, posing::TouchPhase::Moved, circle(at, 200.0f, i), 0.0}, view);
      sink += editor.palette()[39][3].x;
    }));
  }

  {
    // The pure math without the editor: new target, translate, palette.
    scene::Pose pose = scene::rest_pose(rig);
    const std::vector<glm::mat4> globals = scene::global_transforms(rig, pose);
    rows.push_back(time_moves("translate_joint + skinning_palette", [&](int i) {
      const glm::vec3 target =
          posing::drag_target(view.camera, circle({600.0f, 1200.0f}, 60.0f, i), 0.5f);
      posing::translate_joint(rig, globals, glm::mat4(1.0f), joint, target, pose);
      sink += scene::skinning_palette(rig, pose)[39][3].x;
    }));
  }

  std::printf("posing: touch move to joint palette, %zu joints, %d runs x %d moves\n\n",
              rig.joints.size(), runs, moves_per_run);
  std::printf("| %-36s | %10s | %10s | %9s |\n", "case", "median us", "best us", "<= 100 us");
  std::printf("|%s|%s|%s|%s|\n", std::string(38, '-').c_str(), std::string(12, '-').c_str(),
              std::string(12, '-').c_str(), std::string(11, '-').c_str());
  bool all = true;
  for (const Row& row : rows) {
    const bool ok = row.median_us <= 100.0;
    all = all && ok;
    std::printf("| %-36s | %10.2f | %10.2f | %9s |\n", row.name.c_str(), row.median_us, row.best_us,
                ok ? "yes" : "NO");
  }
  std::printf("\n(checksum %g)\n", static_cast<double>(sink));
  return all ? 0 : 2;
}
