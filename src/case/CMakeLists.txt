# sphFoamCase: the case as the applications read it, below the time loop: the
# scene (constant/ and system/ dictionaries), the log-law profile, the
# particles of a time folder, the inlet's buffer. blockParticles, decomposePar,
# postProcess and both back ends depend on it, not on the time loop.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(sphFoamCase STATIC ${sources})
target_include_directories(sphFoamCase PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(sphFoamCase PUBLIC sphFoamSph sphFoamParticles sphFoamIO)
