# What the HTML run report inlines (framework/io/report_assets.h): its own script and
# style (web/report/report.js, report.css) and the plotting library, uPlot,
# installed into web/report/node_modules by tools/bootstrap (`npm ci` from the
# committed lockfile), compiled into libblocksim_io as string constants so the report
# works the same from the build tree, `cmake --install` and the Debian package, and
# nothing is read or downloaded at run or build time. Without node_modules the
# library is built without it, and writing a report is an IoError that says to run
# tools/bootstrap.
set(uplot_dir ${PROJECT_SOURCE_DIR}/web/report/node_modules/uplot)
set(report_assets_cpp ${PROJECT_BINARY_DIR}/generated/report_assets.cpp)
set(report_assets_inputs ${uplot_dir}/dist/uPlot.iife.min.js ${uplot_dir}/dist/uPlot.min.css
                         ${uplot_dir}/LICENSE ${uplot_dir}/package.json)
set(have_uplot TRUE)
foreach(input IN LISTS report_assets_inputs)
  if(NOT EXISTS ${input})
    set(have_uplot FALSE)
  endif()
endforeach()
if(NOT have_uplot)
  message(WARNING "blocksim: web/report/node_modules has no uPlot (run tools/bootstrap, which runs npm ci): "
                  "`--report` will fail with exit 4")
  set(report_assets_inputs "")
endif()
add_custom_command(OUTPUT ${report_assets_cpp}
  COMMAND ${CMAKE_COMMAND} -DUPLOT_DIR=${uplot_dir} -DHAVE_UPLOT=${have_uplot}
          -DPAGE_DIR=${PROJECT_SOURCE_DIR}/web/report -DOUT=${report_assets_cpp}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/io/embed_report_assets.cmake
  DEPENDS ${report_assets_inputs} ${PROJECT_SOURCE_DIR}/web/report/report.js ${PROJECT_SOURCE_DIR}/web/report/report.css
          ${CMAKE_CURRENT_SOURCE_DIR}/io/embed_report_assets.cmake
  COMMENT "Embedding the report's script, style and plotting library"
  VERBATIM)
target_sources(blocksim_io PRIVATE ${report_assets_cpp})
