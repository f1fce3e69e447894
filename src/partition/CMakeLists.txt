# Partitions of a mesh into groups (slabs, blocks, METIS); used by the
# hardware planner and the parallel engines.
target_sources(rheo PRIVATE partition.cpp geometric.cpp lattice.cpp metis.cpp)

# METIS (libmetis-dev) ships no CMake config: find the library and header.
option(RHEO_METIS "Graph partitioning with METIS (libmetis-dev)" ON)
if(RHEO_METIS)
  find_library(RHEO_METIS_LIBRARY NAMES metis REQUIRED)
  find_path(RHEO_METIS_INCLUDE_DIR NAMES metis.h REQUIRED)
  target_include_directories(rheo SYSTEM PRIVATE ${RHEO_METIS_INCLUDE_DIR})
  target_link_libraries(rheo PRIVATE ${RHEO_METIS_LIBRARY})
  target_compile_definitions(rheo PRIVATE RHEO_HAVE_METIS=1)
endif()
