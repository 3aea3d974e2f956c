# sphFoamCpu: the OpenMP back end (instantiations of CpuBackend), and its
# vector pair loop compiled once per instruction set (vector/VectorPairs.H).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
set(vectorSources ${CMAKE_CURRENT_SOURCE_DIR}/vector/VectorIsa.C)
# The vector loop is float (a double build keeps the scalar loop) and x86-64.
if(NOT SPHFOAM_DOUBLE AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(SPHFOAM_CPU_VECTOR_LOOP ON)
  list(APPEND vectorSources ${CMAKE_CURRENT_SOURCE_DIR}/vector/VectorPairsAvx2.C
                            ${CMAKE_CURRENT_SOURCE_DIR}/vector/VectorPairsAvx512.C)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/vector/VectorPairsAvx2.C PROPERTIES COMPILE_OPTIONS "-march=x86-64-v3")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/vector/VectorPairsAvx512.C PROPERTIES COMPILE_OPTIONS "-march=x86-64-v4")
endif()
add_library(sphFoamCpu STATIC ${sources} ${vectorSources})
target_include_directories(sphFoamCpu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/vector)
target_link_libraries(sphFoamCpu PUBLIC sphFoamBackendCommon sphFoamSolver OpenMP::OpenMP_CXX)
target_compile_options(sphFoamCpu PRIVATE ${SPHFOAM_HOT_FLAGS} -march=${SPHFOAM_CPU_ARCH})
if(SPHFOAM_CPU_VECTOR_LOOP)
  target_compile_definitions(sphFoamCpu PRIVATE SPHFOAM_CPU_VECTOR_LOOP=1)
endif()
