// libFuzzer target: the input bytes as a scene file (SceneDocument::parse, read_scene_config,
// the scene as run). A SceneError is the reader's answer to bad input; anything else escapes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "scene/scene_config.hpp"
#include "scene/scene_document.hpp"

namespace {

// The document is named inside a folder that does not exist, so a relative
// [particles] file = "..." (even "../../x") resolves to a path that cannot exist. The reader
// only asks whether that path is a regular file (a stat); it never opens, reads or writes it.
constexpr const char* scene_name = "/nonexistent/sphst_fuzz/scene.toml";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    sphst::SceneDocument document = sphst::SceneDocument::parse(text, scene_name);
    sphst::read_scene_config(document);
    // The scene as run (written to every output folder) must parse back to itself.
    const std::string as_run = document.to_toml();
    if (sphst::SceneDocument::parse(as_run, scene_name).to_toml() != as_run) std::abort();
  } catch (const sphst::SceneError&) {
  }
  return 0;
}
