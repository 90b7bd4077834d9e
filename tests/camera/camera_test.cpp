// The camera: pinhole, GL projection, view projection, rays and on-screen sizes agree.

#include <camera/camera.h>
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

namespace posable::camera {
namespace {

Camera make_camera(DisplayTransform display) {
  Camera c;
  c.intrinsics = {500.0f, 520.0f, 300.5f, 250.25f, 640, 480};
  c.display = display;
  c.camera_to_world = glm::inverse(
      glm::lookAt(glm::vec3(0.4f, 1.2f, 2.0f), glm::vec3(0.0f, 0.5f, 0.0f), glm::vec3(0, 1, 0)));
  c.near_plane = 0.05f;
  c.far_plane = 50.0f;
  return c;
}

const DisplayTransform displays[] = {
    {{640, 480}, 0}, {{1000, 500}, 0}, {{390, 844}, 90}, {{300, 150}, 180}, {{240, 260}, 270}};

TEST(Intrinsics, ProjectAndUnprojectAreInverse) {
  const Intrinsics k{600.0f, 610.0f, 322.0f, 236.0f, 640, 480};
  for (const glm::vec3 c :
       {glm::vec3(0, 0, -1), glm::vec3(0.2f, -0.1f, -0.9f), glm::vec3(-0.5f, 0.3f, -2.5f)}) {
    const glm::vec2 pixel = project(k, c);
    EXPECT_NEAR(glm::length(unproject(k, pixel) * -c.z - c), 0.0f, 1e-5f);
  }
  // +Y up in camera space is up in the image (smaller row).
  EXPECT_LT(project(k, {0.0f, 0.1f, -1.0f}).y, k.cy);
}

TEST(Projection, FullImageGlProjectionMatchesThePinhole) {
  const Intrinsics k{500.0f, 520.0f, 300.5f, 250.25f, 640, 480};
  const glm::mat4 p = projection_matrix(k, {{640, 480}, 0}, 0.05f, 50.0f);
  for (const glm::vec3 c :
       {glm::vec3(0, 0, -1), glm::vec3(0.2f, -0.1f, -0.9f), glm::vec3(-0.5f, 0.3f, -2.5f)}) {
    const glm::vec4 clip = p * glm::vec4(c, 1.0f);
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    // NDC -1..1 spans pixel edges -0.5..size-0.5, with +y up in NDC and down in the image.
    const float u = (ndc.x + 1.0f) * 0.5f * 640.0f - 0.5f;
    const float v = (1.0f - ndc.y) * 0.5f * 480.0f - 0.5f;
    const glm::vec2 expected = project(k, c);
    EXPECT_NEAR(u, expected.x, 1e-3f);
    EXPECT_NEAR(v, expected.y, 1e-3f);
    EXPECT_GT(ndc.z, -1.0f);
    EXPECT_LT(ndc.z, 1.0f);
  }
  // Depth: the near plane maps to -1, the far plane to +1.
  const glm::vec4 n = p * glm::vec4(0, 0, -0.05f, 1);
  const glm::vec4 f = p * glm::vec4(0, 0, -50.0f, 1);
  EXPECT_NEAR(n.z / n.w, -1.0f, 1e-4f);
  EXPECT_NEAR(f.z / f.w, 1.0f, 1e-4f);
}

TEST(Projection, GlProjectionAgreesWithProjectToViewForEveryDisplay) {
  for (const DisplayTransform& d : displays) {
    const Camera cam = make_camera(d);
    const glm::mat4 view_proj = projection_matrix(cam) * view_matrix(cam);
    const auto vw = static_cast<float>(d.view_size.x);
    const auto vh = static_cast<float>(d.view_size.y);
    for (const glm::vec3 w : {glm::vec3(0.0f, 0.5f, 0.0f), glm::vec3(0.3f, 0.8f, -0.4f),
                              glm::vec3(-0.2f, 0.1f, 0.3f)}) {
      const glm::vec4 clip = view_proj * glm::vec4(w, 1.0f);
      const glm::vec2 ndc = glm::vec2(clip) / clip.w;
      const glm::vec2 gl_pixel((ndc.x + 1.0f) * 0.5f * vw - 0.5f,
                               (1.0f - ndc.y) * 0.5f * vh - 0.5f);
      const glm::vec3 p = project_to_view(cam, w);
      EXPECT_NEAR(gl_pixel.x, p.x, 2e-3f) << d.view_size.x << "x" << d.view_size.y;
      EXPECT_NEAR(gl_pixel.y, p.y, 2e-3f) << d.rotation_degrees;
      EXPECT_NEAR(p.z, clip.w, 1e-4f);  // the depth is the clip w
    }
  }
}

TEST(Rays, ViewRayAndUnprojectLandOnTheProjectedPixel) {
  for (const DisplayTransform& d : displays) {
    const Camera cam = make_camera(d);
    for (const glm::vec2 pixel : {glm::vec2(10.0f, 20.0f), glm::vec2(0.5f * glm::vec2(d.view_size)),
                                  glm::vec2(d.view_size) - glm::vec2(3.0f)}) {
      const glm::vec3 at = unproject_from_view(cam, pixel, 1.7f);
      const glm::vec3 back = project_to_view(cam, at);
      EXPECT_NEAR(glm::length(glm::vec2(back) - pixel), 0.0f, 2e-3f);
      EXPECT_NEAR(back.z, 1.7f, 1e-5f);
      const Ray ray = view_ray(cam, pixel);
      EXPECT_NEAR(glm::length(ray.direction), 1.0f, 1e-6f);
      EXPECT_NEAR(glm::length(ray.origin - glm::vec3(cam.camera_to_world[3])), 0.0f, 1e-6f);
      const glm::vec3 along = ray.origin + glm::length(at - ray.origin) * ray.direction;
      EXPECT_NEAR(glm::length(along - at), 0.0f, 1e-4f);
    }
  }
}

TEST(ProjectedSize, MatchesTheDistanceBetweenProjectedPointsNearTheCentre) {
  for (const DisplayTransform& d : displays) {
    Camera cam = make_camera(d);
    cam.intrinsics.fy = cam.intrinsics.fx;  // square pixels: the size is exact across the axis
    cam.intrinsics.cx = 319.5f;
    cam.intrinsics.cy = 239.5f;
    cam.camera_to_world = glm::mat4(1.0f);
    const float depth = 2.5f;
    const glm::vec3 a = project_to_view(cam, {0.0f, 0.0f, -depth});
    const glm::vec3 b = project_to_view(cam, {0.01f, 0.0f, -depth});
    EXPECT_NEAR(projected_size(cam, 0.01f, depth), glm::length(glm::vec2(b - a)), 1e-3f);
  }
  // 640x480 at f = 500 shown 1.25x larger (800x400 crop): 0.1 m at 1 m is 62.5 px. Portrait
  // 390x844 fills with 1.31875: 65.9375 px.
  Camera cam;
  cam.intrinsics = {500.0f, 500.0f, 319.5f, 239.5f, 640, 480};
  cam.display = {{800, 400}, 0};
  EXPECT_NEAR(projected_size(cam, 0.1f, 1.0f), 62.5f, 1e-3f);
  cam.display = {{390, 844}, 90};
  EXPECT_NEAR(projected_size(cam, 0.1f, 1.0f), 65.9375f, 1e-3f);
  // Twice as far is half as big.
  EXPECT_NEAR(projected_size(cam, 0.1f, 2.0f), 0.5f * 65.9375f, 1e-3f);
}

}  // namespace
}  // namespace posable::camera
