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
if(RHEO_SANITIZE)
  target_compile_options(rheo_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(rheo_options INTERFACE -fsanitize=address,undefined)
endif()
if(RHEO_FUZZ)  # coverage for libFuzzer in every library; the targets link -fsanitize=fuzzer
  target_compile_options(rheo_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  target_link_options(rheo_options INTERFACE -fsanitize=address,undefined)
endif()
