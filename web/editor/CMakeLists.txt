# The browser editor of `blocksim serve`, built by Vite into <build>/web/editor/dist. The
# packages come from package-lock.json through `npm ci`, which tools/bootstrap runs
# (no download happens at build time); without them the editor is skipped and
# `blocksim serve` says so on its page.
# A folder of its own: Vite empties it (--emptyOutDir), so not this directory's binary dir.
set(BLOCKSIM_EDITOR_OUT ${CMAKE_CURRENT_BINARY_DIR}/dist)
find_program(BLOCKSIM_NODE node)
if(BLOCKSIM_NODE AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/vite/bin/vite.js)
  file(GLOB_RECURSE editor_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*)
  add_custom_command(
    OUTPUT ${BLOCKSIM_EDITOR_OUT}/index.html
    COMMAND ${BLOCKSIM_NODE} node_modules/vite/bin/vite.js build --logLevel warn --outDir ${BLOCKSIM_EDITOR_OUT}
            --emptyOutDir
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    DEPENDS ${editor_sources} index.html vite.config.js package-lock.json
    COMMENT "Building the browser editor (web/editor)")
  add_custom_target(editor_assets ALL DEPENDS ${BLOCKSIM_EDITOR_OUT}/index.html)
  set(BLOCKSIM_EDITOR_BUILT ON PARENT_SCOPE)
else()
  message(STATUS "blocksim: web/editor's npm packages are not installed (tools/bootstrap runs npm ci); "
                 "blocksim serve will run without its editor page")
endif()
install(DIRECTORY ${BLOCKSIM_EDITOR_OUT}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/blocksim/editor OPTIONAL)

