# sphFoamBackendCommon: what every back end shares (header-only): which option
# combinations each compiles and the dispatch to them, the walls' per-patch
# tables, the update loop body (BackendUpdates.H). No back end includes another.
add_library(sphFoamBackendCommon INTERFACE)
target_include_directories(sphFoamBackendCommon INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphFoamBackendCommon INTERFACE sphFoamSolver)
