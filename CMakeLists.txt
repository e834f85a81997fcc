cmake_minimum_required(VERSION 3.22)
project(basso VERSION 0.1.0 DESCRIPTION "Bas-reliefs from 3D models and depth images, cut on CNC machines"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BASSO_BUILD_TESTS "Build the Catch2 test executables" ON)
option(BASSO_BUILD_BENCH "Build the benchmark programs in bench/" ON)
option(BASSO_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(BASSO_WERROR "Treat compiler warnings as errors (the ci preset)" OFF)

# Every dependency comes from Debian's packages (scripts/setup installs them).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
# libdeflate writes the PNGs' zlib streams (twice zlib's speed at level 1);
# Debian's package has a pkg-config file, no CMake one.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
find_package(tomlplusplus REQUIRED)
find_package(OpenMP REQUIRED)
find_package(hwy 1.0 REQUIRED) # Google Highway: SIMD with run-time dispatch (morph)
# Lettering (design): glyph outlines, shaping and kerning, font lookup by name.
find_package(Freetype REQUIRED)
find_package(harfbuzz CONFIG REQUIRED)
find_package(Fontconfig REQUIRED)
if(BASSO_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
endif()

if(BASSO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# basso_warnings(TARGET): the one set of warnings for basso's own code
# (libraries, the executable, tests, benchmarks), set per target, never
# globally; errors with BASSO_WERROR.
function(basso_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                         $<$<BOOL:${BASSO_WERROR}>:-Werror>)
endfunction()

# basso_module(NAME [DIR FOLDER] [DEPS ...] [PRIVATE_DEPS ...]): the library
# target basso_NAME (alias basso::NAME) built from src/NAME/*.cpp, or from
# src/FOLDER/*.cpp for a target that is a sub-folder of a module (e.g.
# gcode/parse); public headers in include/. Warnings are set per target,
# never globally.
function(basso_module name)
  cmake_parse_arguments(ARG "" "DIR" "DEPS;PRIVATE_DEPS" ${ARGN})
  if(NOT ARG_DIR)
    set(ARG_DIR ${name})
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${ARG_DIR}/*.cpp)
  if(NOT sources)
    # A module whose code has not landed yet: headers only.
    add_library(basso_${name} INTERFACE)
    add_library(basso::${name} ALIAS basso_${name})
    target_include_directories(basso_${name} INTERFACE ${PROJECT_SOURCE_DIR}/include)
    target_link_libraries(basso_${name} INTERFACE ${ARG_DEPS})
    return()
  endif()
  add_library(basso_${name} STATIC ${sources})
  add_library(basso::${name} ALIAS basso_${name})
  set_target_properties(basso_${name} PROPERTIES EXPORT_NAME ${name})
  set_property(GLOBAL APPEND PROPERTY BASSO_LIBRARY_TARGETS basso_${name})
  target_include_directories(basso_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
  basso_warnings(basso_${name})
  target_link_libraries(basso_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
endfunction()

add_subdirectory(src)

if(BASSO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BASSO_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(GNUInstallDirs)
install(TARGETS basso RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY postprocessors/ DESTINATION ${CMAKE_INSTALL_DATADIR}/basso/postprocessors)

# basso as a library: find_package(basso) gives basso::core, basso::relief,
# basso::toolpath, basso::gcode, basso::sim, ... (examples/library uses it).
include(CMakePackageConfigHelpers)
get_property(basso_library_targets GLOBAL PROPERTY BASSO_LIBRARY_TARGETS)
install(TARGETS ${basso_library_targets} basso_io_mesh EXPORT basso-targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/basso DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(basso_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/basso)
install(EXPORT basso-targets NAMESPACE basso:: DESTINATION ${basso_cmake_dir})
configure_package_config_file(src/basso-config.cmake.in ${PROJECT_BINARY_DIR}/basso-config.cmake
                              INSTALL_DESTINATION ${basso_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/basso-config-version.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/basso-config.cmake ${PROJECT_BINARY_DIR}/basso-config-version.cmake
        DESTINATION ${basso_cmake_dir})
