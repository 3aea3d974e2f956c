# One CMake library per folder of src/.
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(particles)
add_subdirectory(sph)
add_subdirectory(solver)
add_subdirectory(backends/cpu)
add_subdirectory(generation)
add_subdirectory(openChannel)
