# Sanitizer builds, applied to rheo's own targets through rheo_options
# (scripts/sanitize-tests.sh, scripts/fuzz.sh, docs/reliability.md):
#   RHEO_SANITIZE  AddressSanitizer + UBSan (LeakSanitizer with it)
#   RHEO_FUZZ      the same, plus libFuzzer's coverage in every object (clang,
#                  -fsanitize=fuzzer-no-link); only tests/fuzz links the fuzzer,
#                  so one build serves the sanitized test suite and the fuzz targets
#   RHEO_TSAN      ThreadSanitizer
# UBSan does not recover: the first report ends the program with an error.
if(RHEO_TSAN AND (RHEO_SANITIZE OR RHEO_FUZZ))
  message(FATAL_ERROR "RHEO_TSAN cannot be combined with RHEO_SANITIZE or RHEO_FUZZ")
endif()
set(rheo_sanitizers "")
if(RHEO_SANITIZE OR RHEO_FUZZ)
  set(rheo_sanitizers address,undefined)
elseif(RHEO_TSAN)
  set(rheo_sanitizers thread)
endif()
if(rheo_sanitizers)
  set(rheo_sanitize_compile ${rheo_sanitizers})
  if(RHEO_FUZZ)
    set(rheo_sanitize_compile fuzzer-no-link,${rheo_sanitizers})
  endif()
  target_compile_options(rheo_options INTERFACE -fsanitize=${rheo_sanitize_compile} -fno-omit-frame-pointer)
  if(NOT RHEO_TSAN)
    target_compile_options(rheo_options INTERFACE -fno-sanitize-recover=undefined)
  endif()
  target_link_options(rheo_options INTERFACE -fsanitize=${rheo_sanitizers})
endif()
