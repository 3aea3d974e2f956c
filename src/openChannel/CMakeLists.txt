# sphFoamOpenChannel: open-channel hydraulics (Manning, log law, ks <-> n) and the
# paper's design of an SPH channel run (Eqs. 10-30, Fig. 9: dx, alpha, C_rough).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(sphFoamOpenChannel STATIC ${sources})
target_include_directories(sphFoamOpenChannel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphFoamOpenChannel PUBLIC sphFoamCore)
# Where the shipped calibration lives when $SPHFOAM_PROJECT_DIR is not set.
target_compile_definitions(sphFoamOpenChannel PRIVATE
  SPHFOAM_OPENCHANNEL_ETC_DIR="${CMAKE_SOURCE_DIR}/etc/openChannel")
set_target_properties(sphFoamOpenChannel PROPERTIES POSITION_INDEPENDENT_CODE ON)
