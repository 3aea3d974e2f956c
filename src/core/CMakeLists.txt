# sphFoamCore: dictionaries, errors, argument list, Time, banner/log.
file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(sphFoamCore STATIC ${sources})
target_include_directories(sphFoamCore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphFoamCore PUBLIC Boost::program_options)
target_compile_definitions(sphFoamCore PUBLIC
  $<$<BOOL:${SPHFOAM_DOUBLE}>:SPHFOAM_DOUBLE>
  SPHFOAM_VERSION="${PROJECT_VERSION}")
set_target_properties(sphFoamCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
