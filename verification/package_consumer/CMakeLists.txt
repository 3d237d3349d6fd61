# A project outside sphst that uses it as an installed package (ctest package.consumer).
cmake_minimum_required(VERSION 3.25)
project(sphst_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(sphst 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE sphst::core)
