# Scenarios, configuration files and --set, Gmsh meshes, outputs (core).
target_sources(rheo_core PRIVATE
  config.cpp config_file.cpp
  scenario.cpp scenario_tables.cpp scenario_object.cpp scenario_tools.cpp
  gmsh_reader.cpp gmsh_sections.cpp mesh_writer.cpp
  output.cpp input_file.cpp)
# The built-in scenarios (builtin_scenarios.hpp) are generated in src/CMakeLists.txt,
# where rheo_core is defined (a custom command serves targets of its own folder).
