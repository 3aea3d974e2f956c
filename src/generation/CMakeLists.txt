# sphFoamGeneration: particle generators for blockParticles (fluid blocks, walls).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(sphFoamGeneration STATIC ${sources})
target_include_directories(sphFoamGeneration PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphFoamGeneration PUBLIC sphFoamCase)
