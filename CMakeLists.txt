cmake_minimum_required(VERSION 3.18)
project(impactsph VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
option(IMPACTSPH_NATIVE "Tune for this machine's CPU (-march=native)" OFF)

find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc>=3.18)
pkg_check_modules(HDF5MPI REQUIRED IMPORTED_TARGET hdf5-openmpi)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

file(GLOB_RECURSE IMPACTSPH_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
list(FILTER IMPACTSPH_LIB_SOURCES EXCLUDE REGEX ".*/src/app/main\\.cpp$")
add_library(impactsph ${IMPACTSPH_LIB_SOURCES})
target_include_directories(impactsph PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(impactsph PUBLIC PkgConfig::PETSC PkgConfig::HDF5MPI MPI::MPI_CXX Eigen3::Eigen m)
# Value-preserving floating-point flags (these are not -ffast-math: no reassociation):
# -fno-math-errno -fno-trapping-math let GCC vectorise the kernel loops (std::sqrt without the
# errno branch, max(0, .) if-converted); -ffp-contract=off forbids a*b+c -> fma, so a build with
# -march=native (IMPACTSPH_NATIVE) or another compiler default gives the same bits as the generic one.
set(IMPACTSPH_FP_FLAGS -fno-math-errno -fno-trapping-math -ffp-contract=off)
target_compile_options(impactsph PRIVATE -Wall -Wextra -Wno-unused-parameter ${IMPACTSPH_FP_FLAGS})
if(IMPACTSPH_NATIVE)
  target_compile_options(impactsph PUBLIC -march=native)
endif()
# Code version recorded in checkpoints, packed states and summary.json: the project version
# and `git describe`, regenerated at every build (src/core/version.cpp includes the header).
set(IMPACTSPH_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/impactsph_version.h)
add_custom_target(impactsph-version
                  COMMAND ${CMAKE_COMMAND} -DVERSION=${PROJECT_VERSION} -DSRC=${CMAKE_SOURCE_DIR}
                          -DOUT=${IMPACTSPH_VERSION_HEADER} -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake
                  BYPRODUCTS ${IMPACTSPH_VERSION_HEADER})
add_dependencies(impactsph impactsph-version)
target_include_directories(impactsph PRIVATE ${CMAKE_BINARY_DIR}/generated)

add_executable(impactsph-app src/app/main.cpp)
set_target_properties(impactsph-app PROPERTIES OUTPUT_NAME impactsph)
target_link_libraries(impactsph-app PRIVATE impactsph)

add_executable(impactsph-bench bench/bench.cpp bench/rhs.cpp)
target_link_libraries(impactsph-bench PRIVATE impactsph)
target_compile_options(impactsph-bench PRIVATE ${IMPACTSPH_FP_FLAGS})

# Issue 11: the low-order impact model (C interface, no PETSc/MPI: model/), the study fits
# (Eigen: fit/), both outside src/ so the library glob does not take them.
add_library(impactsph_model STATIC model/impact_model.cpp)
set_target_properties(impactsph_model PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(impactsph_model PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_compile_options(impactsph_model PRIVATE -Wall -Wextra)
add_executable(impactsph-model model/impactsph_model_cli.c)
target_link_libraries(impactsph-model PRIVATE impactsph_model m)
add_library(impactsph_fit STATIC fit/fit.cpp fit/convergence.cpp)
target_include_directories(impactsph_fit PUBLIC ${CMAKE_SOURCE_DIR}/fit)
target_link_libraries(impactsph_fit PUBLIC Eigen3::Eigen)
add_executable(impactsph-fit fit/impactsph_fit.cpp)
target_link_libraries(impactsph-fit PRIVATE impactsph_fit impactsph_model)
target_compile_options(impactsph-fit PRIVATE -Wall -Wextra)
include(CheckLanguage)
check_language(Fortran)
if(CMAKE_Fortran_COMPILER)
  enable_language(Fortran)
  add_executable(impactsph-model-fortran model/impactsph_model.f90 model/example_fortran.f90)
  target_link_libraries(impactsph-model-fortran PRIVATE impactsph_model)
endif()

enable_testing()
add_subdirectory(tests)
