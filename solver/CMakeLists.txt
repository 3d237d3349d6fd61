# The solver core: one library, one program. Each concern is a folder (see README "Layout").
file(GLOB SPHST_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
list(FILTER SPHST_CORE_SOURCES EXCLUDE REGEX "/app/")

add_library(sphst_core STATIC ${SPHST_CORE_SOURCES})
target_include_directories(sphst_core PUBLIC ${CMAKE_SOURCE_DIR}/solver ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(sphst_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PkgConfig::TOMLPP
                      nlohmann_json::nlohmann_json ${VTK_LIBRARIES})
add_dependencies(sphst_core sphst_build_info)
vtk_module_autoinit(TARGETS sphst_core MODULES ${VTK_LIBRARIES})

add_executable(sphst app/main.cpp app/geometry_command.cpp)
target_link_libraries(sphst PRIVATE sphst_core CLI11::CLI11)
