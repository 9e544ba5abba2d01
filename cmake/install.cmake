# SPDX-License-Identifier: BSD-2-Clause
# Install rules and package files (included from the top CMakeLists.txt when IMPACTSPH_INSTALL):
#   bin/            impactsph, impactsph-bench, impactsph-model, impactsph-fit[, impactsph-model-fortran]
#   lib/            the core (the engine), the packages impactsph_impact and impactsph_verification,
#                   impactsph_model, impactsph_fit[, impactsph_model_fortran]
#   include/impactsph/...           public headers (fit/: fit.hpp, convergence.hpp; fortran/: the .mod)
#   lib/cmake/impactsph/            impactsphConfig.cmake (+ Version, one targets file per component)
#   lib/pkgconfig/                  impactsph-model.pc (no PETSc, no MPI), impactsph.pc (the core),
#                                   impactsph-impact.pc, impactsph-verification.pc (the packages)
#   share/impactsph/                examples/, scripts/, python/ (the reader package), coefficients/
#                                   (the impact model's named coefficient sets, model/coefficients/*.txt)
#   share/doc/impactsph/            README.md, LICENSE, CITATION.cff, docs/*.md
# Everything is relocatable: `cmake --install BUILD --prefix P` works for any P.
include(CMakePackageConfigHelpers)

set(IMPACTSPH_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/impactsph)
set(IMPACTSPH_PKGCONFIG_DIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
set(IMPACTSPH_DATA_DIR ${CMAKE_INSTALL_DATADIR}/impactsph)

# Shared libraries: the installed executables find them relative to themselves.
if(IMPACTSPH_SHARED)
  file(RELATIVE_PATH _impactsph_bin_to_lib /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_LIBDIR})
  set(_impactsph_exes impactsph-app impactsph-bench impactsph-model impactsph-fit)
  if(TARGET impactsph-model-fortran)
    list(APPEND _impactsph_exes impactsph-model-fortran)
  endif()
  set_target_properties(${_impactsph_exes} PROPERTIES INSTALL_RPATH "$ORIGIN/${_impactsph_bin_to_lib}")
  set_target_properties(${IMPACTSPH_PACKAGES_TARGETS} PROPERTIES INSTALL_RPATH "$ORIGIN")  # beside the core
endif()

install(TARGETS impactsph-app impactsph-bench impactsph-model impactsph-fit RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# One export set per component, so that a CFD code that only wants the model needs neither
# PETSc nor MPI nor Eigen to find the package.
install(TARGETS impactsph_model EXPORT impactsph-model-targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS impactsph_fit EXPORT impactsph-fit-targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS impactsph EXPORT impactsph-core-targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h" PATTERN "*.hpp")
install(FILES ${PROJECT_SOURCE_DIR}/fit/fit.hpp ${PROJECT_SOURCE_DIR}/fit/convergence.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/impactsph/fit)
install(EXPORT impactsph-model-targets NAMESPACE impactsph:: DESTINATION ${IMPACTSPH_CMAKE_DIR})
install(EXPORT impactsph-fit-targets NAMESPACE impactsph:: DESTINATION ${IMPACTSPH_CMAKE_DIR})
install(EXPORT impactsph-core-targets NAMESPACE impactsph:: DESTINATION ${IMPACTSPH_CMAKE_DIR})
# The packages over the core (impactsph::impact, impactsph::verification), one export set each.
foreach(_impactsph_pkg ${IMPACTSPH_PACKAGES})
  install(TARGETS impactsph_${_impactsph_pkg} EXPORT impactsph-${_impactsph_pkg}-targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT impactsph-${_impactsph_pkg}-targets NAMESPACE impactsph:: DESTINATION ${IMPACTSPH_CMAKE_DIR})
endforeach()

set(IMPACTSPH_HAVE_FORTRAN OFF)
if(TARGET impactsph_model_fortran)
  set(IMPACTSPH_HAVE_FORTRAN ON)
  install(TARGETS impactsph-model-fortran RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(TARGETS impactsph_model_fortran EXPORT impactsph-model-fortran-targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  # The module file (compiler-specific: built by ${CMAKE_Fortran_COMPILER_ID}) and its source, for
  # other Fortran compilers.
  install(FILES ${IMPACTSPH_FORTRAN_MODULE_DIR}/impactsph_model.mod ${PROJECT_SOURCE_DIR}/model/impactsph_model.f90
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/impactsph/fortran)
  install(EXPORT impactsph-model-fortran-targets NAMESPACE impactsph:: DESTINATION ${IMPACTSPH_CMAKE_DIR})
endif()

# The impact model's named coefficient sets (impactsph-model -coefficients NAME), found relative to
# the installed binaries.
install(FILES ${IMPACTSPH_COEFFICIENT_SETS} DESTINATION ${CMAKE_INSTALL_DATADIR}/${IMPACTSPH_COEFFICIENTS_SUBDIR})
# Examples (options files, study specs, the model's Fortran example), scripts, the Python reader.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION ${IMPACTSPH_DATA_DIR}/examples)
install(FILES ${PROJECT_SOURCE_DIR}/model/example_fortran.f90 DESTINATION ${IMPACTSPH_DATA_DIR}/examples/model)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scripts/ DESTINATION ${IMPACTSPH_DATA_DIR}/scripts USE_SOURCE_PERMISSIONS
        PATTERN "__pycache__" EXCLUDE)
if(EXISTS ${PROJECT_SOURCE_DIR}/python/impactsph)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/python/ DESTINATION ${IMPACTSPH_DATA_DIR}/python
          PATTERN "__pycache__" EXCLUDE PATTERN "*.egg-info" EXCLUDE PATTERN "build" EXCLUDE)
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} FILES_MATCHING PATTERN "*.md")
foreach(_impactsph_doc README.md LICENSE CITATION.cff)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${_impactsph_doc})
    install(FILES ${PROJECT_SOURCE_DIR}/${_impactsph_doc} DESTINATION ${CMAKE_INSTALL_DOCDIR})
  endif()
endforeach()

# C++ runtime libraries a C or Fortran link of the static C++ libraries needs (GCC: stdc++, m):
# the C++ compiler's implicit link libraries that the C compiler does not add.
set(IMPACTSPH_CXX_RUNTIME_LIBS ${CMAKE_CXX_IMPLICIT_LINK_LIBRARIES})
if(CMAKE_C_IMPLICIT_LINK_LIBRARIES)
  list(REMOVE_ITEM IMPACTSPH_CXX_RUNTIME_LIBS ${CMAKE_C_IMPLICIT_LINK_LIBRARIES})
endif()
list(REMOVE_DUPLICATES IMPACTSPH_CXX_RUNTIME_LIBS)
set(IMPACTSPH_CXX_RUNTIME_LDFLAGS "")
foreach(_impactsph_lib ${IMPACTSPH_CXX_RUNTIME_LIBS})
  string(APPEND IMPACTSPH_CXX_RUNTIME_LDFLAGS " -l${_impactsph_lib}")
endforeach()
string(STRIP "${IMPACTSPH_CXX_RUNTIME_LDFLAGS}" IMPACTSPH_CXX_RUNTIME_LDFLAGS)

# The version of the PETSc the core was built with, as the floor (pkg-config and the CMake package).
set(IMPACTSPH_PC_PETSC_VERSION ${PETSC_VERSION})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/impactsphConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/package/impactsphConfig.cmake
                              INSTALL_DESTINATION ${IMPACTSPH_CMAKE_DIR} PATH_VARS IMPACTSPH_DATA_DIR)
# 0.x: a minor version may change the interface.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/package/impactsphConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/package/impactsphConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/package/impactsphConfigVersion.cmake
        DESTINATION ${IMPACTSPH_CMAKE_DIR})

# pkg-config: prefix relative to the .pc file, so the installed tree can move.
file(RELATIVE_PATH IMPACTSPH_PC_TO_PREFIX /${IMPACTSPH_PKGCONFIG_DIR} /)
string(REGEX REPLACE "/$" "" IMPACTSPH_PC_TO_PREFIX "${IMPACTSPH_PC_TO_PREFIX}")
if(IMPACTSPH_SHARED)
  set(IMPACTSPH_PC_MODEL_LIBS "")
  set(IMPACTSPH_PC_MODEL_LIBS_PRIVATE "${IMPACTSPH_CXX_RUNTIME_LDFLAGS}")
else()  # a static library's own dependencies must be on the plain `--libs` line
  set(IMPACTSPH_PC_MODEL_LIBS " ${IMPACTSPH_CXX_RUNTIME_LDFLAGS}")
  set(IMPACTSPH_PC_MODEL_LIBS_PRIVATE "")
endif()
set(IMPACTSPH_PC_FORTRAN_MODDIR "")
if(IMPACTSPH_HAVE_FORTRAN)
  set(IMPACTSPH_PC_FORTRAN_MODDIR "fmoddir=\${includedir}/impactsph/fortran")
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/impactsph-model.pc.in ${CMAKE_CURRENT_BINARY_DIR}/package/impactsph-model.pc @ONLY)
configure_file(${PROJECT_SOURCE_DIR}/cmake/impactsph.pc.in ${CMAKE_CURRENT_BINARY_DIR}/package/impactsph.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/package/impactsph-model.pc ${CMAKE_CURRENT_BINARY_DIR}/package/impactsph.pc
        DESTINATION ${IMPACTSPH_PKGCONFIG_DIR})
foreach(IMPACTSPH_PC_PACKAGE ${IMPACTSPH_PACKAGES})
  configure_file(${PROJECT_SOURCE_DIR}/cmake/impactsph-package.pc.in
                 ${CMAKE_CURRENT_BINARY_DIR}/package/impactsph-${IMPACTSPH_PC_PACKAGE}.pc @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/package/impactsph-${IMPACTSPH_PC_PACKAGE}.pc DESTINATION ${IMPACTSPH_PKGCONFIG_DIR})
endforeach()
