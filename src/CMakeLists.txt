# The parts of rheo, each its own library (docs/architecture.md shows which
# part may include which; tests/architecture checks it):
#   rheo_core   model, engines (registry, reference engine, thread pool), tools, io, run
#   rheo_fast   the fast engine (float32 SIMD, Highway)               -> core
#   rheo_fixed  the bit-accurate circuit model ("fixed", "hybrid")    -> core
#   rheo_hw     hardware planner and mesh partitions (METIS)          -> core
#   rheo_rtl    the Verilated circuit, engine "rtl" (RHEO_RTL)        -> core, fixed, hw
#   rheo_paper  the paper's experiments, the explorer, plots          -> core, fixed, hw
#   rheo        all of them, every engine registered before main (apps, tests, benchmarks)
# A program that embeds the simulator links rheo::core and one engine (say
# rheo::fast) and calls that engine's register function, without METIS,
# gnuplot or Verilator.

# rheo_part(<target> <alias>): one part's static library, with the public
# headers, the project's internal headers (src/) and its warnings.
function(rheo_part target alias)
  add_library(${target} STATIC)
  add_library(rheo::${alias} ALIAS ${target})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${target} PRIVATE rheo_options)
endfunction()

add_subdirectory(realtime)  # own target rheo_realtime: pacer, latency statistics

rheo_part(rheo_core core)
target_link_libraries(rheo_core
  PUBLIC Threads::Threads
  PRIVATE tomlplusplus::tomlplusplus fmt::fmt nlohmann_json::nlohmann_json)
add_subdirectory(model)
add_subdirectory(engines)
add_subdirectory(tools)
add_subdirectory(io)
add_subdirectory(run)
# The built-in scenarios of io (builtin_scenarios.hpp), written from
# scenarios/*.toml at build time.
set(RHEO_BUILTIN_SCENARIOS cube9 fig8_single)
set(builtin_cpp ${CMAKE_CURRENT_BINARY_DIR}/io/builtin_scenarios.cpp)
set(builtin_inputs ${PROJECT_SOURCE_DIR}/cmake/EmbedScenarios.cmake)
foreach(name IN LISTS RHEO_BUILTIN_SCENARIOS)
  list(APPEND builtin_inputs ${PROJECT_SOURCE_DIR}/scenarios/${name}.toml)
endforeach()
list(JOIN RHEO_BUILTIN_SCENARIOS "," builtin_names)
add_custom_command(OUTPUT ${builtin_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${builtin_cpp} -DDIR=${PROJECT_SOURCE_DIR}/scenarios -DNAMES=${builtin_names}
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedScenarios.cmake
  DEPENDS ${builtin_inputs}
  COMMENT "Built-in scenarios from scenarios/*.toml"
  VERBATIM)
target_sources(rheo_core PRIVATE ${builtin_cpp})

add_subdirectory(fast)
add_subdirectory(fixed)
add_subdirectory(hw)
add_subdirectory(partition)  # sources of rheo_hw
add_subdirectory(haptic)  # own target rheo_haptic on rheo_core: the haptic loop and device emulator
include(${PROJECT_SOURCE_DIR}/cmake/Rtl.cmake)
if(RHEO_RTL)
  add_subdirectory(rtl_engine)  # rheo_rtl: the engine "rtl", the Verilated circuit
endif()
add_subdirectory(paper)
# `rheo fit` (rheo_fit) when Ceres Solver is installed (scripts/install-deps.sh does).
find_package(Ceres QUIET)
if(Ceres_FOUND)
  add_subdirectory(fit)
else()
  message(STATUS "Ceres Solver not found: rheo fit is not built (apt install libceres-dev)")
endif()
add_subdirectory(dist)  # rheo_dist: MPI ranks (when MPI is found)

# The whole simulator: every part, and a generated source compiled into each
# program that links it, which registers every engine before main.
set(RHEO_ENGINE_HEADERS "rheo/fast_engine.hpp" "rheo/fixed/engine.hpp")
set(RHEO_ENGINE_REGISTRATIONS registerFastEngine registerFixedEngines)
if(RHEO_RTL)
  list(APPEND RHEO_ENGINE_HEADERS "rheo/rtl/engine.hpp")
  list(APPEND RHEO_ENGINE_REGISTRATIONS registerRtlEngine)
endif()
set(RHEO_ENGINE_INCLUDES "")
foreach(h IN LISTS RHEO_ENGINE_HEADERS)
  string(APPEND RHEO_ENGINE_INCLUDES "#include \"${h}\"\n")
endforeach()
set(RHEO_ENGINE_CALLS "")
foreach(f IN LISTS RHEO_ENGINE_REGISTRATIONS)
  string(APPEND RHEO_ENGINE_CALLS "  rheo::${f}();\n")
endforeach()
configure_file(engines/register_all.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/register_all.cpp @ONLY)
add_library(rheo INTERFACE)
add_library(rheo::rheo ALIAS rheo)
target_link_libraries(rheo INTERFACE rheo_core rheo_fast rheo_fixed rheo_hw rheo_paper $<$<BOOL:${RHEO_RTL}>:rheo_rtl>)
target_sources(rheo INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/register_all.cpp)

# The live view's server: its own library, so that only `rheo serve` links
# Boost.Beast. It needs core only; the program that links it registers the
# engines (through rheo).
add_subdirectory(serve)
