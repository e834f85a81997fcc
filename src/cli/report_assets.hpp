#pragma once
// Text files compiled into basso (cmake/embed_text.cmake, src/CMakeLists.txt):
// the report page's template and script, and three.js r111 with its
// OrbitControls from Debian's libjs-three, so that every report.html is
// self-contained and a copied basso binary still writes working pages.
#include <string_view>

namespace basso::cli::assets {

std::string_view report_page_html();  ///< src/cli/report_page/report.html
std::string_view report_page_js();    ///< src/cli/report_page/report.js
std::string_view report_summary_js(); ///< src/cli/report_page/summary.js
std::string_view three_js();          ///< three.min.js
std::string_view orbit_controls_js(); ///< examples/js/controls/OrbitControls.js

} // namespace basso::cli::assets
