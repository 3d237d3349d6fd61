# The solver core: one library, one program. Each concern is a folder (see README "Layout").
# One library and program per precision of SPHST_PRECISIONS (top-level CMakeLists.txt): Real is
# double, and with the suffix _f32 float (SPHST_REAL_FLOAT: sphst_core_f32, sphst_f32), the
# precision trade the speed issue measures. The two libraries are never linked together.
file(GLOB SPHST_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
list(FILTER SPHST_CORE_SOURCES EXCLUDE REGEX "/app/")

foreach(precision IN LISTS SPHST_PRECISIONS)
  sphst_precision_suffix(${precision} suffix)
  add_library(sphst_core${suffix} STATIC ${SPHST_CORE_SOURCES})
  # Installed, the headers are include/sphst/<folder>/*.hpp: a consumer includes <sphst/run/run_scene.hpp>, and
  # the headers' own includes ("core/types.hpp") resolve against include/sphst.
  target_include_directories(sphst_core${suffix} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/solver>
                             $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
                             $<INSTALL_INTERFACE:include> $<INSTALL_INTERFACE:include/sphst>)
  set_target_properties(sphst_core${suffix} PROPERTIES EXPORT_NAME core${suffix})
  target_link_libraries(sphst_core${suffix} PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PkgConfig::TOMLPP
                        nlohmann_json::nlohmann_json ${VTK_LIBRARIES})
  if(suffix STREQUAL "_f32")
    target_compile_definitions(sphst_core${suffix} PUBLIC SPHST_REAL_FLOAT)
  endif()
  add_dependencies(sphst_core${suffix} sphst_build_info)
  vtk_module_autoinit(TARGETS sphst_core${suffix} MODULES ${VTK_LIBRARIES})

  add_executable(sphst${suffix} app/main.cpp app/analyse_command.cpp app/fingerprint_command.cpp app/geometry_command.cpp app/models_command.cpp)
  target_link_libraries(sphst${suffix} PRIVATE sphst_core${suffix} CLI11::CLI11)
  install(TARGETS sphst_core${suffix} sphst${suffix} EXPORT sphstTargets)
endforeach()

# find_package(sphst) from an installed prefix: the targets sphst::core (and sphst::core_f32) and
# the program sphst, the headers under include/sphst/ (ctest package.consumer builds against them).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sphst
        FILES_MATCHING PATTERN "*.hpp" PATTERN "app" EXCLUDE)
install(FILES ${SPHST_BUILD_INFO} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sphst/sphst)
set(SPHST_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/sphst)
install(EXPORT sphstTargets NAMESPACE sphst:: DESTINATION ${SPHST_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/sphstConfig.cmake.in ${PROJECT_BINARY_DIR}/sphstConfig.cmake
                              INSTALL_DESTINATION ${SPHST_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/sphstConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/sphstConfig.cmake ${PROJECT_BINARY_DIR}/sphstConfigVersion.cmake
        DESTINATION ${SPHST_CMAKE_DIR})
