# sphFoamPostProcessing: the function objects (steadyState, openChannel,
# damBreakFront, hydrostaticPressure: at run time and under postProcess -func)
# and the analyses they call (openChannel; validation: surge front, hydrostatic
# pressure). It reads the case (SceneParameters, time folders): sphFoamCase.
file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(sphFoamPostProcessing STATIC ${sources})
target_include_directories(sphFoamPostProcessing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/functionObjects
  ${CMAKE_CURRENT_SOURCE_DIR}/openChannel ${CMAKE_CURRENT_SOURCE_DIR}/validation)
target_link_libraries(sphFoamPostProcessing PUBLIC sphFoamCase sphFoamParticles sphFoamIO sphFoamOpenChannel PRIVATE Eigen3::Eigen)
target_compile_definitions(sphFoamPostProcessing PRIVATE
  SPHFOAM_VALIDATION_ETC_DIR="${CMAKE_SOURCE_DIR}/etc/validation")
