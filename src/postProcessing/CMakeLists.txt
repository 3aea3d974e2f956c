# sphFoamPostProcessing: run-time function objects (steady-state monitor) and,
# later, the postProcess utilities' sampling (sections, profiles, log-law fit).
file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(sphFoamPostProcessing STATIC ${sources})
target_include_directories(sphFoamPostProcessing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/functionObjects
  ${CMAKE_CURRENT_SOURCE_DIR}/openChannel)
target_link_libraries(sphFoamPostProcessing PUBLIC sphFoamParticles sphFoamIO sphFoamOpenChannel PRIVATE Eigen3::Eigen)
