# sphFoam: weakly compressible SPH for open-channel flow, OpenFOAM-style.
cmake_minimum_required(VERSION 3.18)
project(sphFoam VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SPHFOAM_DOUBLE "Compute in double precision (reference builds); float otherwise" OFF)
option(SPHFOAM_TESTS "Build the GoogleTest suite" ON)
option(SPHFOAM_CUDA "Build the CUDA back end when a CUDA toolkit is found" ON)
option(SPHFOAM_MPI "Build sphFoam -parallel when MPI is found" ON)

# CUDA is optional: without a toolkit the CPU-only build goes on with no error.
set(SPHFOAM_HAVE_CUDA OFF)
if(SPHFOAM_CUDA)
  include(CheckLanguage)
  check_language(CUDA)
  if(CMAKE_CUDA_COMPILER)
    enable_language(CUDA)
    set(SPHFOAM_HAVE_CUDA ON)
    if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
      set(CMAKE_CUDA_ARCHITECTURES 90)
    endif()
  endif()
endif()
message(STATUS "sphFoam: CUDA back end ${SPHFOAM_HAVE_CUDA}, double precision ${SPHFOAM_DOUBLE}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.70 REQUIRED COMPONENTS program_options)
find_package(ZLIB REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(OpenMP REQUIRED COMPONENTS CXX)
# MPI is optional too: without it sphFoam -parallel says so (decomposePar and
# reconstructPar need no MPI).
set(SPHFOAM_HAVE_MPI OFF)
if(SPHFOAM_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(SPHFOAM_HAVE_MPI ON)
  endif()
endif()
message(STATUS "sphFoam: MPI ${SPHFOAM_HAVE_MPI}")

# Hot loops: no libm calls per pair are wanted, but guards (NaN checks) must keep
# working, so no -ffast-math: only the safe parts of it.
set(SPHFOAM_HOT_FLAGS -O3 -fno-math-errno -fno-trapping-math)
# Instruction set of the CPU back end's pair loops (AVX2 + FMA: every x86 server
# of the last decade, the CI machine and the GPU hosts included).
set(SPHFOAM_CPU_ARCH "x86-64-v3" CACHE STRING "-march for the CPU back end")

set(SPHFOAM_BIN_DIR ${CMAKE_SOURCE_DIR}/platforms/bin CACHE PATH "Where the applications go (Alltest --sanitize: its own)")
set(SPHFOAM_LIB_DIR ${CMAKE_SOURCE_DIR}/platforms/lib CACHE PATH "Where shared libraries go")

add_subdirectory(src)
add_subdirectory(applications)

if(SPHFOAM_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
