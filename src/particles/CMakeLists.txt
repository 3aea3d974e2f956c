# sphFoamParticles: particle storage (structure of arrays) and the cell-linked
# neighbour search (CellGrid, CellList). The neighbour visit is header-only.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(sphFoamParticles STATIC ${sources})
target_include_directories(sphFoamParticles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphFoamParticles PUBLIC sphFoamCore OpenMP::OpenMP_CXX)
target_compile_options(sphFoamParticles PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${SPHFOAM_HOT_FLAGS}>)
set_target_properties(sphFoamParticles PROPERTIES POSITION_INDEPENDENT_CODE ON)
