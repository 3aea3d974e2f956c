# sphFoamPostProcessing: run-time function objects (steady-state monitor) and,
# the postProcess utilities' analyses (openChannel; validation: surge front,
# hydrostatic pressure).
file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(sphFoamPostProcessing STATIC ${sources})
target_include_directories(sphFoamPostProcessing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/functionObjects
  ${CMAKE_CURRENT_SOURCE_DIR}/openChannel ${CMAKE_CURRENT_SOURCE_DIR}/validation)
target_link_libraries(sphFoamPostProcessing PUBLIC sphFoamParticles sphFoamIO sphFoamOpenChannel PRIVATE Eigen3::Eigen)
target_compile_definitions(sphFoamPostProcessing PRIVATE
  SPHFOAM_VALIDATION_ETC_DIR="${CMAKE_SOURCE_DIR}/etc/validation")
