// libFuzzer target: the input's lines as `sphst run --set` assignments (SceneDocument::apply_override),
// each applied in turn to a valid scene, then read_scene_config and the scene as run. A
// SceneError is the answer to a bad assignment or to the scene it makes; anything else escapes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "run/physics_fingerprint.hpp"
#include "scene/scene_config.hpp"
#include "scene/scene_document.hpp"

namespace {

constexpr const char* scene_name = "/nonexistent/sphst_fuzz/scene.toml";  // as fuzz_scene_reader.cpp: no file is reachable

// The valid scene the assignments start from: the physics fingerprint's CSF rod (two phases,
// surface tension, viscosity, a random initial velocity), parsed once.
const sphst::SceneDocument& base_scene() {
  static const sphst::SceneDocument base =  // named as fuzz_scene_reader names its input
      sphst::SceneDocument::parse(sphst::fingerprint_cases().front().scene.to_toml(), scene_name);
  return base;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view input(reinterpret_cast<const char*>(data), size);
  try {
    sphst::SceneDocument document = base_scene();
    while (!input.empty()) {
      const std::size_t end = std::min(input.find('\n'), input.size());
      document.apply_override(input.substr(0, end));
      input.remove_prefix(std::min(end + 1, input.size()));
    }
    sphst::read_scene_config(document);
    const std::string as_run = document.to_toml();  // the scene as run parses back to itself
    if (sphst::SceneDocument::parse(as_run, scene_name).to_toml() != as_run) std::abort();
  } catch (const sphst::SceneError&) {
  }
  return 0;
}
