# The solver core: one library, one program. Each concern is a folder (see README "Layout").
# One library and program per precision of SPHST_PRECISIONS (top-level CMakeLists.txt): Real is
# double, and with the suffix _f32 float (SPHST_REAL_FLOAT: sphst_core_f32, sphst_f32), the
# precision trade the speed issue measures. The two libraries are never linked together.
file(GLOB SPHST_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
list(FILTER SPHST_CORE_SOURCES EXCLUDE REGEX "/app/")

foreach(precision IN LISTS SPHST_PRECISIONS)
  sphst_precision_suffix(${precision} suffix)
  add_library(sphst_core${suffix} STATIC ${SPHST_CORE_SOURCES})
  target_include_directories(sphst_core${suffix} PUBLIC ${CMAKE_SOURCE_DIR}/solver ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(sphst_core${suffix} PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PkgConfig::TOMLPP
                        nlohmann_json::nlohmann_json ${VTK_LIBRARIES})
  if(suffix STREQUAL "_f32")
    target_compile_definitions(sphst_core${suffix} PUBLIC SPHST_REAL_FLOAT)
  endif()
  add_dependencies(sphst_core${suffix} sphst_build_info)
  vtk_module_autoinit(TARGETS sphst_core${suffix} MODULES ${VTK_LIBRARIES})

  add_executable(sphst${suffix} app/main.cpp app/analyse_command.cpp app/fingerprint_command.cpp app/geometry_command.cpp app/models_command.cpp)
  target_link_libraries(sphst${suffix} PRIVATE sphst_core${suffix} CLI11::CLI11)
endforeach()
