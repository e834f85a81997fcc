# Module targets and their one-way dependencies (ARCHITECTURE.md).
basso_module(core)

# CGAL stays inside io's mesh code: a separate static library that io links
# privately, so no other target ever sees a CGAL header.
file(GLOB basso_mesh_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/mesh/*.cpp)
if(basso_mesh_sources)
  add_library(basso_io_mesh STATIC ${basso_mesh_sources})
  target_include_directories(basso_io_mesh PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/io)
  basso_warnings(basso_io_mesh)
  target_link_libraries(basso_io_mesh PUBLIC basso::core PRIVATE CGAL::CGAL OpenMP::OpenMP_CXX)
else()
  add_library(basso_io_mesh INTERFACE)
endif()

basso_module(io DEPS basso::core
             PRIVATE_DEPS basso_io_mesh OpenEXR::OpenEXR PNG::PNG PkgConfig::LIBDEFLATE
                          OpenMP::OpenMP_CXX)
basso_module(relief DEPS basso::core PRIVATE_DEPS OpenMP::OpenMP_CXX)
basso_module(tool DEPS basso::core PRIVATE_DEPS tomlplusplus::tomlplusplus)
basso_module(morph DEPS basso::core basso::tool PRIVATE_DEPS OpenMP::OpenMP_CXX hwy::hwy)
# Highway's foreach_target.h re-includes envelope_simd.cpp by its path under
# src/; no fused multiply-add contraction, so that every target (and the
# scalar code) computes the same float expressions bit for bit.
target_include_directories(basso_morph PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(basso_morph PRIVATE -ffp-contract=off)
basso_module(toolpath DEPS basso::core basso::tool basso::morph PRIVATE_DEPS OpenMP::OpenMP_CXX)
# Compositions above relief and morph: the tool-aware relief, coin faces and
# their lettering (FreeType, HarfBuzz and fontconfig stay private to design).
basso_module(design DEPS basso::core basso::relief basso::tool basso::morph
             PRIVATE_DEPS OpenMP::OpenMP_CXX Freetype::Freetype harfbuzz::harfbuzz
                          Fontconfig::Fontconfig)
# The G-code parser (canonical motion from any program's text) needs core
# only, so the simulator can read G-code without the toolpath and writer.
basso_module(gcode_parse DIR gcode/parse DEPS basso::core)
basso_module(gcode DEPS basso::core basso::toolpath basso::gcode_parse
             PRIVATE_DEPS tomlplusplus::tomlplusplus OpenMP::OpenMP_CXX)
basso_module(sim DEPS basso::core basso::tool basso::gcode_parse PRIVATE_DEPS OpenMP::OpenMP_CXX)
# The sweep's cell loops (Sweeper::lowest_tips_row, and lower_cells merging a
# row into the map) vectorize without errno (their square roots are of values
# clamped at 0) and FP traps (their selects); neither changes a result. No FMA contraction: its AVX2 / AVX-512 clones
# give the very results of the default build.
set_source_files_properties(sim/sweep.cpp sim/lower_cells.cpp PROPERTIES COMPILE_OPTIONS
                            "-fno-math-errno;-fno-trapping-math;-ffp-contract=off")

# The command-line tool: the only target that links CLI11.
file(GLOB basso_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(FILTER basso_cli_sources EXCLUDE REGEX ".*/main\\.cpp$")
# The report page (src/cli/report_page/) and three.js r111 with its
# OrbitControls from Debian's libjs-three, compiled into basso as text
# (cmake/embed_text.cmake), so every report.html is self-contained and a
# copied basso binary still writes working pages.
find_file(BASSO_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH REQUIRED)
find_file(BASSO_ORBIT_CONTROLS_JS OrbitControls.js
          PATHS /usr/share/javascript/three/examples/js/controls NO_DEFAULT_PATH REQUIRED)
set(basso_page_dir ${CMAKE_CURRENT_SOURCE_DIR}/cli/report_page)
set(basso_page_files ${basso_page_dir}/report.html ${basso_page_dir}/report.js
    ${basso_page_dir}/summary.js ${BASSO_THREE_JS} ${BASSO_ORBIT_CONTROLS_JS})
set(basso_report_assets ${PROJECT_BINARY_DIR}/generated/report_assets.cpp)
string(JOIN "|" basso_page_files_arg ${basso_page_files})
add_custom_command(OUTPUT ${basso_report_assets}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${basso_report_assets} -DNAMESPACE=basso::cli::assets
          "-DNAMES=report_page_html|report_page_js|report_summary_js|three_js|orbit_controls_js"
          "-DFILES=${basso_page_files_arg}" -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${basso_page_files} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding the report page and three.js" VERBATIM)
list(APPEND basso_cli_sources ${basso_report_assets})
add_library(basso_cli STATIC ${basso_cli_sources})
target_include_directories(basso_cli PUBLIC ${PROJECT_SOURCE_DIR}/include
                                           ${CMAKE_CURRENT_SOURCE_DIR}/cli)
basso_warnings(basso_cli)
target_compile_definitions(basso_cli PRIVATE
  BASSO_VERSION="${PROJECT_VERSION}"
  BASSO_POST_DIR="${PROJECT_SOURCE_DIR}/postprocessors"
  BASSO_INSTALLED_POST_DIR="${CMAKE_INSTALL_PREFIX}/share/basso/postprocessors")
target_link_libraries(basso_cli PUBLIC basso::core basso::io basso::relief basso::tool
  basso::morph basso::toolpath basso::design basso::gcode basso::sim CLI11::CLI11 tomlplusplus::tomlplusplus
  OpenMP::OpenMP_CXX)

add_executable(basso cli/main.cpp)
basso_warnings(basso)
target_link_libraries(basso PRIVATE basso_cli)
set_target_properties(basso PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
