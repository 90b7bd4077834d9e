// The shaders name their modes (SHADE_*, SKIN_*, HANDLE_*, declared in the prologue the renderer
// writes from engine/render/src/shader_modes.h) instead of comparing mode uniforms with numbers.
// That every name exists is checked by the shaders compiling, in every GL test.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace {

TEST(ShaderModes, ModeUniformsAreComparedWithNamedConstants) {
  const std::regex bare(R"((u_shade|u_skin_mode|u_handle_kind)\s*[!=<>]=?\s*[0-9])");
  int files = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(POSABLE_SOURCE_DIR) + "/shaders")) {
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_FALSE(std::regex_search(text.str(), bare)) << entry.path();
    ++files;
  }
  EXPECT_GE(files, 10);
}

}  // namespace
