# sphFoamParallelRun: sphFoam -parallel (MPI ranks, ghosts, migration). Built
# only when CMake finds MPI (SPHFOAM_HAVE_MPI); decomposePar and reconstructPar
# (sphFoamParallel) need no MPI.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(sphFoamParallelRun STATIC ${sources})
target_include_directories(sphFoamParallelRun PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphFoamParallelRun PUBLIC sphFoamParallel sphFoamBackends MPI::MPI_CXX)
