# The page of `rheo serve`: web/src and the npm packages it imports (three, uPlot,
# lil-gui, installed into web/node_modules by scripts/install-deps.sh) are copied
# next to the rheo program, into <build>/apps/rheo/web, which the server serves;
# `cmake --install` puts them in share/rheo/web. No bundler: the page loads plain
# ES modules through an import map (web/src/index.html).

set(RHEO_WEB_DIR ${PROJECT_BINARY_DIR}/apps/rheo/web CACHE INTERNAL "where the page of rheo serve is built")
# Every file of web/src (a new module needs no edit here).
file(GLOB page CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/src/*)
set(modules ${CMAKE_CURRENT_SOURCE_DIR}/node_modules)
# source (relative to node_modules) -> destination (relative to the web dir)
set(vendor
  three/build/three.module.js vendor/three.module.js
  three/build/three.core.js vendor/three.core.js
  three/examples/jsm/controls/OrbitControls.js vendor/addons/controls/OrbitControls.js
  uplot/dist/uPlot.esm.js vendor/uPlot.esm.js
  uplot/dist/uPlot.min.css vendor/uPlot.min.css
  lil-gui/dist/lil-gui.esm.js vendor/lil-gui.esm.js
  lil-gui/dist/lil-gui.css vendor/lil-gui.css
  three/LICENSE vendor/LICENSE.three
  uplot/LICENSE vendor/LICENSE.uplot
  lil-gui/LICENSE.md vendor/LICENSE.lil-gui)

set(outputs)
function(rheo_web_copy from to)
  add_custom_command(OUTPUT ${RHEO_WEB_DIR}/${to}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${from} ${RHEO_WEB_DIR}/${to}
                     DEPENDS ${from} COMMENT "web: ${to}" VERBATIM)
  set(outputs ${outputs} ${RHEO_WEB_DIR}/${to} PARENT_SCOPE)
endfunction()

foreach(file IN LISTS page)
  rheo_web_copy(${CMAKE_CURRENT_SOURCE_DIR}/src/${file} ${file})
endforeach()

if(EXISTS ${modules}/.package-lock.json)
  # Reconfigure when `npm ci` changes the installed packages.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${modules}/.package-lock.json)
  list(LENGTH vendor n)
  math(EXPR last "${n} - 1")
  foreach(i RANGE 0 ${last} 2)
    math(EXPR j "${i} + 1")
    list(GET vendor ${i} from)
    list(GET vendor ${j} to)
    rheo_web_copy(${modules}/${from} ${to})
  endforeach()
  set(RHEO_WEB_COMPLETE ON CACHE INTERNAL "the page has its npm packages")
else()
  message(WARNING "web/node_modules is missing: the page of `rheo serve` will lack three.js, uPlot and lil-gui. "
                  "Run scripts/install-deps.sh (it runs `npm ci` in web/), then configure again.")
  set(RHEO_WEB_COMPLETE OFF CACHE INTERNAL "the page has its npm packages")
endif()

add_custom_target(rheo_web ALL DEPENDS ${outputs})
if(TARGET rheo_cli)
  add_dependencies(rheo_cli rheo_web)
endif()
install(DIRECTORY ${RHEO_WEB_DIR}/ DESTINATION share/rheo/web)
