# SPDX-License-Identifier: BSD-2-Clause
# Issue 35: the documentation checked against the program. docs_columns: the column dictionary
# of docs/user-guide.md against a tiny impact's impact.csv header and summary.json keys (both
# ways). docs_options: every option README.md and docs/*.md name exists in -help (the union
# over the cases). docs_version: impactsph -version prints the version the build recorded.
# docs_layering: the layering of docs/architecture.md on the #include lines of src/ and include/
# (check_layering.py): no folder-level cycle, no engine folder includes a package (impact/,
# verification/, and the case package outside src/, tests/case_package/), no package includes
# another; docs_layering_self_test: the check fails on scratch copies with an injected include of
# each kind.
add_test(NAME docs_columns
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/columns.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:impactsph-app>
                 ${CMAKE_CURRENT_BINARY_DIR}/columns)
set_tests_properties(docs_columns PROPERTIES TIMEOUT 120 LABELS docs)
add_test(NAME docs_options
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/options.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:impactsph-app>
                 ${CMAKE_CURRENT_BINARY_DIR}/options)
set_tests_properties(docs_options PROPERTIES TIMEOUT 300 LABELS docs)
add_test(NAME docs_version
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:impactsph-app> -DHEADER=${IMPACTSPH_VERSION_HEADER}
                 -DSRC=${PROJECT_SOURCE_DIR} -DPROJECT_VERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/version.cmake)
set_tests_properties(docs_version PROPERTIES TIMEOUT 60 LABELS docs)
add_test(NAME docs_layering COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_layering PROPERTIES TIMEOUT 60 LABELS docs)
add_test(NAME docs_layering_self_test
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py --self-test ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_layering_self_test PROPERTIES TIMEOUT 60 LABELS docs)
# style_clang_format: every C and C++ file of the project matches .clang-format (clang-format 14,
# Debian 12; another version skips, exit 77); style_clang_format_self_test: the check fails on a
# mis-formatted file and passes after --fix.
add_test(NAME style_clang_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/format-check ${PROJECT_SOURCE_DIR})
set_tests_properties(style_clang_format PROPERTIES TIMEOUT 120 LABELS docs SKIP_RETURN_CODE 77)
add_test(NAME style_clang_format_self_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/format_self_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(style_clang_format_self_test PROPERTIES TIMEOUT 60 LABELS docs SKIP_RETURN_CODE 77)
