# sphFoamParallel: the data side of parallel runs (the decomposition of a case
# into processorN folders, shared by decomposePar and reconstructPar); no MPI.
# Sources are listed, not globbed: the MPI run (mpi/, sphFoamParallelRun) needs
# MPI and builds apart, only when CMake finds it.
add_library(sphFoamParallel STATIC Decomposition.C ProcessorCase.C)
target_include_directories(sphFoamParallel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphFoamParallel PUBLIC sphFoamCase)
