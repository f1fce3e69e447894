# The circuit's RTL (rtl/, docs/rtl.md): option RHEO_RTL, on by default where
# Verilator is installed. Included from src/CMakeLists.txt and tests/CMakeLists.txt.
include_guard(GLOBAL)
find_package(verilator QUIET HINTS $ENV{VERILATOR_ROOT})
set(_rheo_rtl_default OFF)
if(verilator_FOUND)
  set(_rheo_rtl_default ON)
endif()
option(RHEO_RTL "Build the Verilated RTL of the circuit (engine 'rtl', RTL benches)" ${_rheo_rtl_default})
if(RHEO_RTL AND NOT verilator_FOUND)
  message(FATAL_ERROR "RHEO_RTL=ON needs Verilator (scripts/install-deps.sh installs it)")
endif()
find_program(RHEO_VERILATOR verilator)
set(RHEO_RTL_DIR ${PROJECT_SOURCE_DIR}/rtl CACHE INTERNAL "RTL sources")
# Arguments of every verilate() call: optimized, warnings as in the lint test.
set(RHEO_VERILATOR_ARGS -O3 -Wall -Wno-fatal ${RHEO_RTL_DIR}/lint_waivers.vlt CACHE INTERNAL "verilate() arguments")
