// Prints a table of medians:
//  - CPU cost per frame of forward kinematics + palette, palette upload, and draw submission
//    (model, handles, shadow) for rigs of 100 and 1,000 joints;
//  - a 100k-vertex draw with GPU skinning (LBS, DQS) against the same mesh without a skin,
//    waited for with glFinish, on whatever GL the context gives (llvmpipe here).

#include <render/offscreen.h>
#include <render/renderer.h>
#include <scene/pose.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <glm/gtc/quaternion.hpp>
#include <string>
#include <vector>

namespace {

using namespace posable;
using Clock = std::chrono::steady_clock;

double median_ms(int runs, const std::function<void()>& before,
                 const std::function<void()>& timed) {
  std::vector<double> samples;
  for (int i = 0; i < runs; ++i) {
    before();
    const auto t0 = Clock::now();
    timed();
    samples.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::nth_element(samples.begin(), samples.begin() + runs / 2, samples.end());
  return samples[static_cast<std::size_t>(runs / 2)];
}

// A tube of rings x segments vertices along +Y (length 2), skinned to a chain of `joints`.
scene::Model make_model(int rings, int segments, int joints, bool skinned) {
  scene::Model model;
  model.name = "bench";
  scene::Mesh mesh;
  const float pi = 3.14159265358979f;
  for (int r = 0; r < rings; ++r) {
    const float y = 2.0f * static_cast<float>(r) / static_cast<float>(rings - 1);
    const float t = y / 2.0f * static_cast<float>(joints - 1);
    const int j0 = std::min(static_cast<int>(t), joints - 2);
    const float f = std::clamp(t - static_cast<float>(j0), 0.0f, 1.0f);
    for (int s = 0; s < segments; ++s) {
      const float phi = 2.0f * pi * static_cast<float>(s) / static_cast<float>(segments);
      mesh.positions.emplace_back(0.3f * std::cos(phi), y, 0.3f * std::sin(phi));
      mesh.normals.emplace_back(std::cos(phi), 0.0f, std::sin(phi));
      if (skinned) {
        mesh.joints.emplace_back(j0, j0 + 1, 0, 0);
        mesh.weights.emplace_back(1.0f - f, f, 0.0f, 0.0f);
      }
    }
  }
  for (int r = 0; r + 1 < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const auto a = static_cast<std::uint32_t>(r * segments + s);
      const auto b = static_cast<std::uint32_t>(r * segments + (s + 1) % segments);
      const auto c = a + static_cast<std::uint32_t>(segments);
      const auto d = b + static_cast<std::uint32_t>(segments);
      mesh.indices.insert(mesh.indices.end(), {a, c, b, b, c, d});
    }
  }
  model.meshes.push_back(mesh);
  for (int j = 0; j < joints; ++j) {
    const float y = 2.0f * static_cast<float>(j) / static_cast<float>(joints - 1);
    model.skeleton.joints.push_back({std::to_string(j), j - 1, {0.0f, y, 0.0f}, 0.02f});
  }
  return model;
}

render::FrameParams frame(glm::ivec2 size) {
  render::FrameParams params;
  camera::Camera& c = params.camera;
  c.intrinsics = {0.9f * static_cast<float>(size.y),
                  0.9f * static_cast<float>(size.y),
                  0.5f * static_cast<float>(size.x) - 0.5f,
                  0.5f * static_cast<float>(size.y) - 0.5f,
                  size.x,
                  size.y};
  c.display.view_size = size;
  c.camera_to_world[3] = glm::vec4(0.0f, 1.0f, 3.2f, 1.0f);
  return params;
}

}  // namespace

int main() {
  std::string error;
  auto context = render::OffscreenContext::create(render::ContextApi::Gles3, error);
  if (!context) {
    std::fprintf(stderr, "render_bench: %s\n", error.c_str());
    return 1;
  }
  auto renderer = render::Renderer::create(&render::OffscreenContext::get_proc_address, error);
  if (!renderer) {
    std::fprintf(stderr, "render_bench: %s\n", error.c_str());
    return 1;
  }
  const glm::ivec2 size(640, 480);
  render::FrameParams params = frame(size);
  if (error = renderer->bind_offscreen(size); !error.empty()) {
    std::fprintf(stderr, "render_bench: %s\n", error.c_str());
    return 1;
  }
  auto wait = [&] { renderer->finish(); };
  std::printf("GL: %s\n\n", renderer->is_gles() ? "OpenGL ES context" : "desktop GL context");

  std::printf("%-44s %12s %12s\n", "per frame, CPU (median of 200)", "100 joints", "1000 joints");
  double fk[2], upload[2], model_only[2], handles[2], shadow[2], submit[2];
  for (int k = 0; k < 2; ++k) {
    const int joints = k == 0 ? 100 : 1000;
    const scene::Model model = make_model(200, 50, joints, true);  // 10k vertices
    renderer->upload(model);
    scene::Pose pose = scene::rest_pose(model.skeleton);
    std::vector<glm::mat4> palette;
    int frame_index = 0;
    auto animate = [&] {
      ++frame_index;
      for (std::size_t j = 1; j < pose.local.size(); ++j) {
        pose.local[j].rotation = glm::angleAxis(
            0.3f * std::sin(0.05f * static_cast<float>(frame_index + static_cast<int>(j))) /
                static_cast<float>(joints) * 10.0f,
            glm::vec3(0.0f, 0.0f, 1.0f));
      }
    };
    fk[k] =
        median_ms(200, animate, [&] { palette = scene::skinning_palette(model.skeleton, pose); });
    upload[k] = median_ms(
        200, [&] { renderer->draw(params); }, [&] { renderer->set_palette(palette); });
    model_only[k] = median_ms(200, wait, [&] { renderer->draw(params); });
    params.draw_handles = true;
    handles[k] = median_ms(200, wait, [&] { renderer->draw(params); });
    params.draw_handles = false;
    params.plane = render::GroundPlane{};
    shadow[k] = median_ms(200, wait, [&] { renderer->draw(params); });
    params.draw_handles = true;
    params.pose_mode = true;
    params.plane = render::GroundPlane{};
    submit[k] = median_ms(200, wait, [&] { renderer->draw(params); });
    params.draw_handles = false;
    params.pose_mode = false;
    params.plane.reset();
  }
  std::printf("%-44s %12.3f %12.3f ms\n", "forward kinematics + palette (scene)", fk[0], fk[1]);
  std::printf("%-44s %12.3f %12.3f ms\n", "palette upload (set_palette)", upload[0], upload[1]);
  std::printf("%-44s %12.3f %12.3f ms\n", "draw submission (model only)", model_only[0],
              model_only[1]);
  std::printf("%-44s %12.3f %12.3f ms\n", "draw submission (model + handles)", handles[0],
              handles[1]);
  std::printf("%-44s %12.3f %12.3f ms\n", "draw submission (model + shadow)", shadow[0], shadow[1]);
  std::printf("%-44s %12.3f %12.3f ms\n", "draw submission (pose mode, handles, shadow)", submit[0],
              submit[1]);
  std::printf("%-44s %12.3f %12.3f ms\n\n", "total", fk[0] + upload[0] + submit[0],
              fk[1] + upload[1] + submit[1]);

  // 100k vertices (400 rings x 250 segments), 200k triangles, at 640x480, waited for.
  const scene::Model skinned = make_model(400, 250, 100, true);
  const scene::Model plain = make_model(400, 250, 100, false);
  // Rounds interleave the three variants so that load from other processes hits them alike; the
  // ratio is the median of the per-round ratios.
  auto timed_draw = [&](scene::SkinningMethod method) {
    params.skinning = method;
    renderer->finish();
    const auto t0 = Clock::now();
    renderer->draw(params);
    renderer->finish();
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  };
  const int rounds = 21;
  std::vector<double> plain_ms, lbs_ms, dqs_ms, lbs_ratio, dqs_ratio;
  for (int r = 0; r < rounds; ++r) {
    renderer->upload(plain);
    timed_draw(scene::SkinningMethod::Linear);  // warm: first use of new buffers
    plain_ms.push_back(timed_draw(scene::SkinningMethod::Linear));
    renderer->upload(skinned);
    timed_draw(scene::SkinningMethod::Linear);
    lbs_ms.push_back(timed_draw(scene::SkinningMethod::Linear));
    dqs_ms.push_back(timed_draw(scene::SkinningMethod::DualQuaternion));
    lbs_ratio.push_back(lbs_ms.back() / plain_ms.back());
    dqs_ratio.push_back(dqs_ms.back() / plain_ms.back());
  }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  std::printf("%-44s %12s %12s\n", "100k-vertex draw, 640x480 (median of 21)", "ms", "ratio");
  std::printf("%-44s %12.2f %12.2f\n", "unskinned", median(plain_ms), 1.0);
  std::printf("%-44s %12.2f %12.2f\n", "GPU linear blend skinning", median(lbs_ms),
              median(lbs_ratio));
  std::printf("%-44s %12.2f %12.2f\n", "GPU dual-quaternion skinning", median(dqs_ms),
              median(dqs_ratio));
  const std::string gl_error = renderer->take_gl_error();
  if (!gl_error.empty()) {
    std::fprintf(stderr, "render_bench: %s\n", gl_error.c_str());
    return 1;
  }
  return 0;
}
