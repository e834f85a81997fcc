# A program that uses basso as a library, through its installed CMake package:
#   cmake --install build/release --prefix /tmp/basso-prefix
#   cmake -S examples/library -B /tmp/carve -DCMAKE_PREFIX_PATH=/tmp/basso-prefix
#   cmake --build /tmp/carve && /tmp/carve/carve_dome /tmp/basso-prefix/share/basso/postprocessors
# CI builds and runs it this way (scripts/test-install).
cmake_minimum_required(VERSION 3.22)
project(carve_dome LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(basso 0.1 REQUIRED)

add_executable(carve_dome carve_dome.cpp)
target_link_libraries(carve_dome PRIVATE basso::relief basso::toolpath basso::gcode basso::sim)
