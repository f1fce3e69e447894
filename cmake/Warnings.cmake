# Project-wide compile options, applied to rheo's own targets through
# the interface target rheo_options.
add_library(rheo_options INTERFACE)
target_compile_options(rheo_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  # Reproducible floating point: no fused multiply-add contraction.
  -ffp-contract=off
  # GCC 12 reports false -Wrestrict positives inside std::string (GCC bug 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(RHEO_WERROR)
  target_compile_options(rheo_options INTERFACE -Werror)
endif()
include(${CMAKE_CURRENT_LIST_DIR}/Sanitizers.cmake)  # RHEO_SANITIZE, RHEO_FUZZ, RHEO_TSAN
