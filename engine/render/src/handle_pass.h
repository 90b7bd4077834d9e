#pragma once
// The posing handles: a ray-traced sphere per joint at its posed position and a thin link to its
// parent, drawn over the model with a depth buffer of their own so they show through it. Each
// sphere is at least params.handle_min_radius_mm on screen (camera::projected_size, the size
// picking uses for the drawn radius). Quads are built on the CPU each frame and drawn in one
// non-instanced call per kind: instancing tiny meshes is slow on software rasterisers, and a
// screen-facing quad is all a ray-traced sphere needs. Private to posable::render; GL thread only.

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "gl_object.h"
#include "pass.h"
#include "program.h"

namespace posable::render::detail {

class HandlePass {
 public:
  std::string init(const Gl& gl);

  /// Draws frame.model's handles (when params.draw_handles). Leaves depth test on, depth writes
  /// on and blending off.
  void draw(const PassContext& frame);

 private:
  // One corner of a sphere's or link's screen-facing quad.
  struct Vertex {
    glm::vec4 a;  // sphere: centre, radius; link: start, half width
    glm::vec4 b;  // link: end
    glm::vec4 color;
    glm::vec2 corner;  // (-1..1, -1..1) for spheres; (-1..1 across, 0..1 along) for links
  };

  // A stream of quads, four vertices each, over a shared index buffer that grows as needed.
  struct QuadBatch {
    GlVertexArray vao;
    GlBuffer vertex_buffer;
    GlBuffer index_buffer;
    std::size_t quad_capacity = 0;
    std::vector<Vertex> vertices;
  };

  void init_batch(QuadBatch& batch);
  void draw_batch(QuadBatch& batch, DrawStats& stats);
  // Sphere centres (world) and radii (world) with the on-screen minimum.
  void spheres(const PassContext& frame, std::vector<glm::vec4>& out) const;

  const Gl* gl_ = nullptr;
  Program program_;
  QuadBatch spheres_;
  QuadBatch links_;
  std::vector<glm::vec4> sphere_data_;
};

}  // namespace posable::render::detail
