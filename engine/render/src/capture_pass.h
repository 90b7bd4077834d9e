#pragma once
// GPU skinning read back: one mesh of the uploaded model skinned by the same skinning.glsl as the
// mesh pass and captured through transform feedback, so tests and tools can compare it with the
// CPU reference (scene::skin_mesh). Stalls the pipeline; not for frames. Private to
// posable::render; GL thread only.

#include <scene/skinning.h>

#include <string>

#include "gl_object.h"
#include "program.h"

namespace posable::render::detail {

struct GpuMesh;
class GpuModel;

class CapturePass {
 public:
  std::string init(const Gl& gl);

  /// Skins `mesh` of `model` with `method` and the current palette into `out`. A framebuffer must
  /// be bound that accepts draws (a surfaceless context refuses them on framebuffer 0, even with
  /// rasterisation off). Returns an error when the buffer cannot be read.
  std::string read(const GpuModel& model, const GpuMesh& mesh, scene::SkinningMethod method,
                   scene::SkinnedVertices& out);

 private:
  const Gl* gl_ = nullptr;
  Program program_;
  GlBuffer buffer_;
};

}  // namespace posable::render::detail
