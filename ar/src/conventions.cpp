#include <ar/conventions.h>

#include <cmath>

namespace posable::ar {
namespace {

// Flips the camera's Y and Z axes: OpenCV (+Y down, +Z forward) <-> GL (+Y up, -Z forward).
glm::dmat4 flip_yz() {
  glm::dmat4 m(1.0);
  m[1][1] = -1.0;
  m[2][2] = -1.0;
  return m;
}

}  // namespace

glm::dmat4 opencv_to_gl_camera(const glm::dmat4& camera_to_world_opencv) {
  return camera_to_world_opencv * flip_yz();
}

glm::dmat4 gl_to_opencv_camera(const glm::dmat4& camera_to_world_gl) {
  return camera_to_world_gl * flip_yz();
}

glm::dmat4 pose_from_opencv_extrinsics(const glm::dvec3& rvec, const glm::dvec3& tvec) {
  const double angle = glm::length(rvec);
  const glm::dquat q = angle > 1e-15 ? glm::angleAxis(angle, rvec / angle) : glm::dquat(1, 0, 0, 0);
  const glm::dmat4 world_to_camera = pose_from(tvec, q);
  return opencv_to_gl_camera(glm::inverse(world_to_camera));
}

glm::dmat4 pose_from(const glm::dvec3& translation, const glm::dquat& rotation) {
  glm::dmat4 m = glm::mat4_cast(glm::normalize(rotation));
  m[3] = glm::dvec4(translation, 1.0);
  return m;
}

glm::dvec3 translation_of(const glm::dmat4& pose) { return glm::dvec3(pose[3]); }

glm::dquat rotation_of(const glm::dmat4& pose) {
  return glm::normalize(glm::quat_cast(glm::dmat3(pose)));
}

glm::dmat4 z_up_to_y_up() {
  glm::dmat4 m(0.0);
  m[0][0] = 1.0;   // x -> x
  m[1][2] = -1.0;  // y -> -z
  m[2][1] = 1.0;   // z -> y
  m[3][3] = 1.0;
  return m;
}

glm::dmat4 tum_to_session(const glm::dvec3& t, const glm::dquat& q, WorldAxes world) {
  const glm::dmat4 to_world = world == WorldAxes::ZUp ? z_up_to_y_up() : glm::dmat4(1.0);
  return to_world * opencv_to_gl_camera(pose_from(t, q));
}

void session_to_tum(const glm::dmat4& pose, WorldAxes world, glm::dvec3& t, glm::dquat& q) {
  const glm::dmat4 from_world =
      world == WorldAxes::ZUp ? glm::transpose(z_up_to_y_up()) : glm::dmat4(1.0);
  const glm::dmat4 m = from_world * gl_to_opencv_camera(pose);
  t = translation_of(m);
  q = rotation_of(m);
}

}  // namespace posable::ar
