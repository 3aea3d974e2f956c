# Applications are thin mains over the libraries; installed to platforms/bin.
function(sphfoam_application name)
  add_executable(${name} ${ARGN})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${SPHFOAM_BIN_DIR})
endfunction()

add_subdirectory(solvers/sphFoam)
add_subdirectory(utilities/preProcessing/blockParticles)
add_subdirectory(utilities/preProcessing/channelDesign)
add_subdirectory(utilities/postProcessing/postProcess)
add_subdirectory(utilities/postProcessing/channelCalibration)
add_subdirectory(utilities/parallelProcessing/decomposePar)
add_subdirectory(utilities/parallelProcessing/reconstructPar)
