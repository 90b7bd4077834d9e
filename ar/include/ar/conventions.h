#pragma once
// The one place where pose conventions meet at the file and SDK boundary: OpenCV/TUM camera axes
// (+X right, +Y down, looking down +Z) against the project's GL camera axes (+X right, +Y up,
// looking down -Z), and TUM trajectory poses. The pinhole projection and its GL projection matrix
// are the camera model's (camera/camera.h). Thread-safe: pure functions.

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace posable::ar {

/// Camera-to-world with OpenCV camera axes -> camera-to-world with GL camera axes (and back; the
/// conversion is its own inverse): flips the camera's Y and Z axes.
glm::dmat4 opencv_to_gl_camera(const glm::dmat4& camera_to_world_opencv);
glm::dmat4 gl_to_opencv_camera(const glm::dmat4& camera_to_world_gl);

/// Camera-to-world (GL axes) from OpenCV's world-to-camera rvec/tvec as solvePnP returns them
/// (rotation as a Rodrigues vector).
glm::dmat4 pose_from_opencv_extrinsics(const glm::dvec3& rvec, const glm::dvec3& tvec);

/// Rigid pose from a translation and a unit quaternion, and back.
glm::dmat4 pose_from(const glm::dvec3& translation, const glm::dquat& rotation);
glm::dvec3 translation_of(const glm::dmat4& pose);
glm::dquat rotation_of(const glm::dmat4& pose);

/// World axes of a file. TUM and most motion-capture data use +Z up; the project uses +Y up.
enum class WorldAxes { YUp, ZUp };

/// A TUM trajectory pose (camera-to-world, OpenCV camera axes, given world axes) -> session pose
/// (camera-to-world, GL camera axes, +Y up world), and the inverse.
glm::dmat4 tum_to_session(const glm::dvec3& t, const glm::dquat& q, WorldAxes world);
void session_to_tum(const glm::dmat4& pose, WorldAxes world, glm::dvec3& t, glm::dquat& q);

/// Rotation taking +Z-up world coordinates to +Y-up ones: (x, y, z) -> (x, z, -y).
glm::dmat4 z_up_to_y_up();

}  // namespace posable::ar
