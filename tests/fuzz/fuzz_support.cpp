#include "fuzz_target.h"

#include <unistd.h>

#include <fstream>
#include <map>
#include <system_error>

#include "fuzz_registry.h"

namespace posable::fuzz {

std::map<std::string, Target>& registry() {
  static std::map<std::string, Target> targets;
  return targets;
}

bool register_target(const char* name, Target target) {
  registry()[name] = target;
  return true;
}

// Removes the scratch folder when the process ends normally.
struct ScratchFolder {
  std::filesystem::path path;
  ~ScratchFolder() {
    std::error_code ec;
    if (!path.empty()) std::filesystem::remove_all(path, ec);
  }
};

std::filesystem::path scratch_folder() {
  static const ScratchFolder folder{[] {
    std::error_code ec;
    const std::filesystem::path shm("/dev/shm");
    const std::filesystem::path base =
        std::filesystem::is_directory(shm, ec) ? shm : std::filesystem::temp_directory_path();
    std::filesystem::path f = base / ("posable_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(f, ec);
    return f;
  }()};
  return folder.path;
}

std::filesystem::path write_input(const std::string& name, const std::uint8_t* data,
                                  std::size_t size) {
  std::filesystem::path path = scratch_folder() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

scene::ImportLimits fuzz_limits() {
  scene::ImportLimits limits;
  limits.max_file_bytes = 8u << 20;
  limits.max_vertices = 200'000;
  limits.max_triangles = 200'000;
  limits.max_image_pixels = 1u << 22;
  limits.max_texture_pixels = 1u << 22;
  limits.max_json_bytes = 4u << 20;
  return limits;
}

int load_as(const std::uint8_t* data, std::size_t size, const char* ext) {
  const std::filesystem::path file = write_input(std::string("input") + ext, data, size);
  const scene::LoadResult r = scene::load_model(file.string(), fuzz_limits());
  // What every reader promises once it succeeds (load_model checks it too; a failure here is a
  // reader bug the fuzzer should see).
  if (r.ok()) {
    for (const scene::Mesh& m : r.model.meshes) {
      for (const std::uint32_t i : m.indices) {
        if (i >= m.positions.size()) __builtin_trap();
      }
    }
  }
  return 0;
}

}  // namespace posable::fuzz
