# The replay page of `bimanip view` (web/: three.js, uPlot, MuJoCo's WebAssembly build, from npm
# by package-lock.json), bundled by vite into share/bimanip/web beside bin/, in the build tree as
# installed, where the command finds it. scripts/setup installs the npm packages (`npm ci`);
# without them the page is not built and `bimanip view` says so.
include(GNUInstallDirs)
option(BIMANIP_BUILD_WEB "Build the replay page of bimanip view (needs npm and web/node_modules)" ON)
find_program(BIMANIP_NPM npm)
if(NOT BIMANIP_BUILD_WEB)
  return()
endif()
if(NOT BIMANIP_NPM OR NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/.bin/vite)
  message(STATUS "bimanip: the replay page is not built: npm or web/node_modules missing (scripts/setup)")
  return()
endif()

file(GLOB_RECURSE BIMANIP_WEB_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/*.js ${CMAKE_CURRENT_SOURCE_DIR}/src/*.css)
set(BIMANIP_WEB_OUT ${CMAKE_BINARY_DIR}/share/bimanip/web)
add_custom_command(
  OUTPUT ${BIMANIP_WEB_OUT}/index.html
  COMMAND ${BIMANIP_NPM} run --silent build -- --logLevel error --outDir ${BIMANIP_WEB_OUT} --emptyOutDir
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  DEPENDS ${BIMANIP_WEB_SOURCES} index.html vite.config.js package.json package-lock.json
  COMMENT "Building the replay page (vite)"
  VERBATIM)
add_custom_target(bimanip_web ALL DEPENDS ${BIMANIP_WEB_OUT}/index.html)
install(DIRECTORY ${BIMANIP_WEB_OUT}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/bimanip/web)
