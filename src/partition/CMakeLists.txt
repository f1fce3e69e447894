# Partitions of a mesh into groups (slabs, blocks, METIS), part of rheo_hw;
# used by the hardware planner and the RTL engine's P_M modules.
target_sources(rheo_hw PRIVATE partition.cpp geometric.cpp lattice.cpp metis.cpp)

# METIS (libmetis-dev) ships no CMake config: find the library and header.
option(RHEO_METIS "Graph partitioning with METIS (libmetis-dev)" ON)
if(RHEO_METIS)
  find_library(RHEO_METIS_LIBRARY NAMES metis REQUIRED)
  find_path(RHEO_METIS_INCLUDE_DIR NAMES metis.h REQUIRED)
  target_include_directories(rheo_hw SYSTEM PRIVATE ${RHEO_METIS_INCLUDE_DIR})
  target_link_libraries(rheo_hw PRIVATE ${RHEO_METIS_LIBRARY})
  target_compile_definitions(rheo_hw PRIVATE RHEO_HAVE_METIS=1)
endif()
