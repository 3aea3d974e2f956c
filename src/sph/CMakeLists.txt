# sphFoamSph: header-only physics terms (SPH_HD), shared by every back end.
add_library(sphFoamSph INTERFACE)
target_include_directories(sphFoamSph INTERFACE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(sphFoamSph INTERFACE sphFoamCore)
