add_subdirectory(rheo)
