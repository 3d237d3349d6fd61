// libFuzzer target: the first byte chooses the dimension (2 or 3) and the number of phases
// (1 to 3), the rest is particle CSV text for read_particle_csv. Only SceneError is expected.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "scene/scene_document.hpp"
#include "setup/particle_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int dim = 2 + data[0] % 2;
  const int num_phases = 1 + data[0] / 2 % 3;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  try {
    sphst::read_particle_csv(in, "fuzz_input.csv", dim, num_phases);
  } catch (const sphst::SceneError&) {
  }
  return 0;
}
