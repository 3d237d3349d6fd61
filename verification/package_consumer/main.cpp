// Uses the installed sphst core as a consumer would: reads a scene held in memory and prints the
// build's physics fingerprint, which must equal `sphst fingerprint`'s (ctest package.consumer).
#include <cstdio>

#include <sphst/run/physics_fingerprint.hpp>
#include <sphst/sphst/build_info.hpp>

int main() {
  std::printf("sphst %s\n%s\n", sphst::build_info::version, sphst::physics_fingerprint().hash.c_str());
  return 0;
}
