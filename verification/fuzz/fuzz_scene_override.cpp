// libFuzzer target: the input's lines as `sphst run --set` assignments (SceneDocument::apply_override),
// each applied in turn to a valid scene held here, then read_scene_config and the scene as run. A
// SceneError is the answer to a bad assignment or to the scene it makes; anything else escapes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "scene/scene_config.hpp"
#include "scene/scene_document.hpp"

namespace {

constexpr const char* scene_name = "/nonexistent/sphst_fuzz/scene.toml";  // as fuzz_scene_reader.cpp

constexpr std::string_view base_scene = R"(dim = 2
[domain]
min = [0.0, 0.0]
max = [0.5, 1.0]
periodic = [true, true]
[discretization]
dx = 0.05
kernel = "quintic"
hdx = 1.5
[[phase]]
name = "outer"
rho0 = 1.0
c = 20.0
[[phase]]
name = "inner"
rho0 = 1.0
c = 20.0
[physics]
surface_tension = { model = "csf", sigma = 1.0 }
[particles]
fill_phase = 0
[[particles.region]]
shape = "band"
axis = 1
min = 0.25
max = 0.75
phase = 1
[time]
t_end = 0.5
dt = "auto"
[output]
every = 200
)";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view input(reinterpret_cast<const char*>(data), size);
  try {
    sphst::SceneDocument document = sphst::SceneDocument::parse(base_scene, scene_name);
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
