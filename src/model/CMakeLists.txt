target_sources(rheo PRIVATE lattice.cpp load_schedule.cpp mesh.cpp model.cpp stability.cpp surface.cpp)
