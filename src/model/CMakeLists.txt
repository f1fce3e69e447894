target_sources(rheo PRIVATE lattice.cpp mesh.cpp model.cpp stability.cpp surface.cpp)
