// What the HTML run report inlines, compiled in at build time
// (framework/io/report_assets.cmake): the plotting library (uPlot, MIT licence, from
// web/report/node_modules) and the report's own script and style sheet
// (web/report/report.js, report.css).
#pragma once

#include <string_view>

namespace blocksim {

struct ReportAssets {
  std::string_view library_name, library_version;  // version empty: built without the library
  std::string_view library_script, library_style, library_licence;
  std::string_view page_script, page_style;
  bool has_library() const { return !library_script.empty(); }
};

const ReportAssets& report_assets();

}  // namespace blocksim
