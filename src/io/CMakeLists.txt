target_sources(rheo PRIVATE config.cpp scenario.cpp gmsh_reader.cpp output.cpp)
