# sphFoamBackends: picks the back end of a run (cpu | cuda | auto), with or
# without the CUDA back end in the build.
add_library(sphFoamBackends STATIC BackendSelection.C)
target_include_directories(sphFoamBackends PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphFoamBackends PUBLIC sphFoamCpu)
if(SPHFOAM_HAVE_CUDA)
  target_link_libraries(sphFoamBackends PUBLIC sphFoamCuda)
  target_compile_definitions(sphFoamBackends PRIVATE SPHFOAM_HAVE_CUDA)
endif()
