# The sanitizer and fuzzing options (ci/sanitize.sh, CMakePresets.json preset "sanitize").
# SPHST_SANITIZE: every target compiled and linked with AddressSanitizer (with LeakSanitizer) and
# UndefinedBehaviorSanitizer, which stops at the first report (known bugs outside sphst are
# listed in ci/sanitizer_ignorelist.txt). SPHST_FUZZ: the libFuzzer targets of verification/fuzz/
# (Clang only). Either one compiles toml++ from its headers instead of linking Debian's shared
# library, so the sanitizers (and libFuzzer's coverage) see the parser.
option(SPHST_SANITIZE "Build every target with -fsanitize=address,undefined" OFF)
option(SPHST_FUZZ "Build the libFuzzer targets and their fuzz tests (needs Clang)" OFF)

if(SPHST_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SPHST_FUZZ needs Clang for libFuzzer (got ${CMAKE_CXX_COMPILER_ID}): "
                      "configure with cmake --preset sanitize or -DCMAKE_CXX_COMPILER=clang++")
endif()
if(SPHST_SANITIZE)
  set(sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_compile_options(${sanitize_flags} -fsanitize-ignorelist=${PROJECT_SOURCE_DIR}/ci/sanitizer_ignorelist.txt)
  add_link_options(${sanitize_flags})
endif()
if(SPHST_SANITIZE OR SPHST_FUZZ)
  set_target_properties(PkgConfig::TOMLPP PROPERTIES INTERFACE_COMPILE_OPTIONS "" INTERFACE_LINK_LIBRARIES ""
                                                     INTERFACE_COMPILE_DEFINITIONS TOML_HEADER_ONLY=1)
endif()
