# sphFoamIO: time folders (lagrangian field files, ascii/binary), VTK series.
file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(sphFoamIO STATIC ${sources})
target_include_directories(sphFoamIO PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphFoamIO PUBLIC sphFoamCore PRIVATE ${VTK_LIBRARIES} ZLIB::ZLIB)
set_target_properties(sphFoamIO PROPERTIES POSITION_INDEPENDENT_CODE ON)
