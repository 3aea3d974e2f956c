sphfoam_application(sphFoam sphFoam.C)
target_link_libraries(sphFoam PRIVATE sphFoamBackends)
