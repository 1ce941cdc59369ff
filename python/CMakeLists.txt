# The Python package tspcn: the C++ core as the extension module tspcn._tspcn (pybind11) beside
# the package's own Python files, both in ${CMAKE_BINARY_DIR}/python/tspcn (put
# ${CMAKE_BINARY_DIR}/python on PYTHONPATH, see docs/python.md).
pybind11_add_module(_tspcn src/module.cpp)
target_link_libraries(_tspcn PRIVATE tspcn)
set(TSPCN_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
set_target_properties(_tspcn PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${TSPCN_PYTHON_DIR}/tspcn)

file(GLOB TSPCN_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tspcn/*.py)
add_custom_target(tspcn_python_files ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${TSPCN_PYTHON_DIR}/tspcn
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${TSPCN_PYTHON_FILES} ${TSPCN_PYTHON_DIR}/tspcn/
  DEPENDS ${TSPCN_PYTHON_FILES}
  COMMENT "Python package files")

if(TSPCN_BUILD_TESTS)
  add_test(NAME python_tests
    COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_tests PROPERTIES
    ENVIRONMENT "PYTHONPATH=${TSPCN_PYTHON_DIR};TSPCN_SHARED_DIR=${TSPCN_SHARED_DIR};TSPCN_CLI=$<TARGET_FILE:tspcn_cli>")
endif()
