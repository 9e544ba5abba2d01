# SPDX-License-Identifier: BSD-2-Clause
cmake_minimum_required(VERSION 3.18)
project(impactsph VERSION 0.1.0 LANGUAGES C CXX)

# Top level, or inside another project (add_subdirectory / FetchContent): paths below are this
# project's own (PROJECT_SOURCE_DIR, CMAKE_CURRENT_BINARY_DIR), never the including project's.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(IMPACTSPH_TOP_LEVEL ON)
else()
  set(IMPACTSPH_TOP_LEVEL OFF)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(IMPACTSPH_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
option(IMPACTSPH_NATIVE "Tune for this machine's CPU (-march=native)" OFF)
option(IMPACTSPH_SHARED "Build the libraries (core, impact, verification, model, fit) as shared libraries" ${BUILD_SHARED_LIBS})
option(IMPACTSPH_BUILD_TESTS "Build the CTest suite (tests/)" ${IMPACTSPH_TOP_LEVEL})
option(IMPACTSPH_INSTALL "Generate the install rules and the CMake / pkg-config package files" ON)
if(IMPACTSPH_SHARED)
  set(IMPACTSPH_LIBRARY_TYPE SHARED)
else()
  set(IMPACTSPH_LIBRARY_TYPE STATIC)
endif()
include(GNUInstallDirs)

find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc>=3.18)
pkg_check_modules(HDF5MPI REQUIRED IMPORTED_TARGET hdf5-openmpi)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# The engine library (namespace impactsph::core once installed or included): every src/**/*.cpp
# outside the packages and the application. Each package (src/<package>/) is a library of its own
# over it, the way an application sits over PETSc: the impact (src/impact/: impactsph_impact,
# impactsph::impact) and the verification cases (src/verification/: impactsph_verification,
# impactsph::verification). The application (src/app/) links the packages (docs/architecture.md).
set(IMPACTSPH_PACKAGES impact verification)
file(GLOB_RECURSE IMPACTSPH_ALL_SOURCES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
set(IMPACTSPH_LIB_SOURCES ${IMPACTSPH_ALL_SOURCES})
list(FILTER IMPACTSPH_LIB_SOURCES EXCLUDE REGEX "^src/app/")
set(IMPACTSPH_APP_SOURCES ${IMPACTSPH_ALL_SOURCES})
list(FILTER IMPACTSPH_APP_SOURCES INCLUDE REGEX "^src/app/")
set(IMPACTSPH_PACKAGES_TARGETS "")
foreach(_impactsph_pkg ${IMPACTSPH_PACKAGES})
  set(IMPACTSPH_${_impactsph_pkg}_SOURCES ${IMPACTSPH_ALL_SOURCES})
  list(FILTER IMPACTSPH_${_impactsph_pkg}_SOURCES INCLUDE REGEX "^src/${_impactsph_pkg}/")
  list(FILTER IMPACTSPH_LIB_SOURCES EXCLUDE REGEX "^src/${_impactsph_pkg}/")
  list(APPEND IMPACTSPH_PACKAGES_TARGETS impactsph_${_impactsph_pkg})
endforeach()
add_library(impactsph ${IMPACTSPH_LIBRARY_TYPE} ${IMPACTSPH_LIB_SOURCES})
add_library(impactsph::core ALIAS impactsph)
set_target_properties(impactsph PROPERTIES EXPORT_NAME core)
target_include_directories(impactsph PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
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
set(IMPACTSPH_VERSION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/impactsph_version.h)
add_custom_target(impactsph-version
                  COMMAND ${CMAKE_COMMAND} -DVERSION=${PROJECT_VERSION} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}
                          -DOUT=${IMPACTSPH_VERSION_HEADER} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/version.cmake
                  BYPRODUCTS ${IMPACTSPH_VERSION_HEADER})
add_dependencies(impactsph impactsph-version)
target_include_directories(impactsph PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# The packages: impactsph_<package> (impactsph::<package>), each over the engine only, with the
# engine's warnings and floating-point flags (the same bits as when they were part of it).
foreach(_impactsph_pkg ${IMPACTSPH_PACKAGES})
  add_library(impactsph_${_impactsph_pkg} ${IMPACTSPH_LIBRARY_TYPE} ${IMPACTSPH_${_impactsph_pkg}_SOURCES})
  add_library(impactsph::${_impactsph_pkg} ALIAS impactsph_${_impactsph_pkg})
  set_target_properties(impactsph_${_impactsph_pkg} PROPERTIES EXPORT_NAME ${_impactsph_pkg})
  target_link_libraries(impactsph_${_impactsph_pkg} PUBLIC impactsph)
  target_compile_options(impactsph_${_impactsph_pkg} PRIVATE -Wall -Wextra -Wno-unused-parameter ${IMPACTSPH_FP_FLAGS})
endforeach()

# The application: -case NAME runs a case of a package (src/app/cases.cpp).
add_executable(impactsph-app ${IMPACTSPH_APP_SOURCES})
set_target_properties(impactsph-app PROPERTIES OUTPUT_NAME impactsph)
target_link_libraries(impactsph-app PRIVATE ${IMPACTSPH_PACKAGES_TARGETS})

add_executable(impactsph-bench bench/bench.cpp bench/rhs.cpp)
target_link_libraries(impactsph-bench PRIVATE impactsph)
target_compile_options(impactsph-bench PRIVATE ${IMPACTSPH_FP_FLAGS})

# Issue 11: the low-order impact model (C interface, no PETSc/MPI: model/), the study fits
# (Eigen: fit/), both outside src/ so the library glob does not take them.
add_library(impactsph_model ${IMPACTSPH_LIBRARY_TYPE} model/impact_model.cpp)
add_library(impactsph::model ALIAS impactsph_model)
set_target_properties(impactsph_model PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME model)
target_include_directories(impactsph_model PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_options(impactsph_model PRIVATE -Wall -Wextra)
# Named coefficient sets (impactsph-model -coefficients NAME; docs/model.md): model/coefficients/*.txt,
# copied into the build tree's share/impactsph/coefficients (found there by the build tree's
# binaries) and installed into <prefix>/share/impactsph/coefficients (cmake/install.cmake), found
# relative to the installed binary (relocatable), or at the configured prefix.
set(IMPACTSPH_COEFFICIENTS_SUBDIR impactsph/coefficients)
file(GLOB IMPACTSPH_COEFFICIENT_SETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/model/coefficients/*.txt)
foreach(_impactsph_set ${IMPACTSPH_COEFFICIENT_SETS})
  get_filename_component(_impactsph_set_name ${_impactsph_set} NAME)
  configure_file(${_impactsph_set} ${CMAKE_CURRENT_BINARY_DIR}/share/${IMPACTSPH_COEFFICIENTS_SUBDIR}/${_impactsph_set_name} COPYONLY)
endforeach()
if(IMPACTSPH_SHARED)  # the code lives in lib/ (the shared library), else in the executable in bin/
  file(RELATIVE_PATH _impactsph_coefficients_rel /${CMAKE_INSTALL_LIBDIR} /${CMAKE_INSTALL_DATADIR}/${IMPACTSPH_COEFFICIENTS_SUBDIR})
  target_compile_definitions(impactsph_model PRIVATE IMPACTSPH_MODEL_SHARED)
  target_link_libraries(impactsph_model PRIVATE ${CMAKE_DL_LIBS})
else()
  file(RELATIVE_PATH _impactsph_coefficients_rel /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_DATADIR}/${IMPACTSPH_COEFFICIENTS_SUBDIR})
endif()
target_compile_definitions(impactsph_model PRIVATE
  IMPACTSPH_MODEL_COEFFICIENTS_REL="${_impactsph_coefficients_rel}"
  IMPACTSPH_MODEL_BUILD_COEFFICIENTS="${CMAKE_CURRENT_BINARY_DIR}/share/${IMPACTSPH_COEFFICIENTS_SUBDIR}"
  IMPACTSPH_MODEL_INSTALL_COEFFICIENTS="${CMAKE_INSTALL_FULL_DATADIR}/${IMPACTSPH_COEFFICIENTS_SUBDIR}")
add_executable(impactsph-model model/impactsph_model_cli.c)
target_link_libraries(impactsph-model PRIVATE impactsph_model m)
add_library(impactsph_fit ${IMPACTSPH_LIBRARY_TYPE} fit/fit.cpp fit/convergence.cpp)
add_library(impactsph::fit ALIAS impactsph_fit)
set_target_properties(impactsph_fit PROPERTIES EXPORT_NAME fit)
# fit.hpp and convergence.hpp: included by name (build tree: fit/; installed: include/impactsph/fit)
target_include_directories(impactsph_fit PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/fit>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/impactsph/fit>)
target_link_libraries(impactsph_fit PUBLIC Eigen3::Eigen)
add_executable(impactsph-fit fit/impactsph_fit.cpp)
target_link_libraries(impactsph-fit PRIVATE impactsph_fit impactsph_model)
target_compile_options(impactsph-fit PRIVATE -Wall -Wextra)
include(CheckLanguage)
check_language(Fortran)
if(CMAKE_Fortran_COMPILER)
  enable_language(Fortran)
  # The ISO_C_BINDING module (impactsph::model_fortran: its .mod directory and the C library).
  set(IMPACTSPH_FORTRAN_MODULE_DIR ${CMAKE_CURRENT_BINARY_DIR}/fortran-modules)
  add_library(impactsph_model_fortran ${IMPACTSPH_LIBRARY_TYPE} model/impactsph_model.f90)
  add_library(impactsph::model_fortran ALIAS impactsph_model_fortran)
  set_target_properties(impactsph_model_fortran PROPERTIES Fortran_MODULE_DIRECTORY ${IMPACTSPH_FORTRAN_MODULE_DIR}
                        POSITION_INDEPENDENT_CODE ON EXPORT_NAME model_fortran)
  target_include_directories(impactsph_model_fortran PUBLIC $<BUILD_INTERFACE:${IMPACTSPH_FORTRAN_MODULE_DIR}>
                                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/impactsph/fortran>)
  target_link_libraries(impactsph_model_fortran PUBLIC impactsph_model)
  add_executable(impactsph-model-fortran model/example_fortran.f90)
  target_link_libraries(impactsph-model-fortran PRIVATE impactsph_model_fortran)
endif()

if(IMPACTSPH_INSTALL)
  include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/install.cmake)
endif()

if(IMPACTSPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
