# sphFoamSolver: the back-end interface, the
# integrator drivers and the time loop. Knows no back end (they are injected).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(sphFoamSolver STATIC ${sources})
target_include_directories(sphFoamSolver PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(sphFoamSolver PUBLIC sphFoamCase sphFoamPostProcessing OpenMP::OpenMP_CXX)
