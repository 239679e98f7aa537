# The Python module `tutrace`: the extension _tutrace (pybind11, Debian's pybind11-dev)
# beside the package's Python files, laid out as the package in
# ${PROJECT_BINARY_DIR}/python/tutrace so PYTHONPATH=build/python imports it.

# The first python3 on PATH with NumPy (the one the tests run), unless one was named.
function(tutrace_python_has_numpy result candidate)
  execute_process(COMMAND "${candidate}" -c "import numpy" RESULT_VARIABLE failed OUTPUT_QUIET ERROR_QUIET)
  if(failed)
    set(${result} FALSE PARENT_SCOPE)
  endif()
endfunction()
if(NOT Python3_EXECUTABLE)
  find_program(TUTRACE_PYTHON3 NAMES python3 NAMES_PER_DIR VALIDATOR tutrace_python_has_numpy REQUIRED)
  set(Python3_EXECUTABLE "${TUTRACE_PYTHON3}")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

set(TUTRACE_PYTHON_PACKAGE_DIR "${PROJECT_BINARY_DIR}/python/tutrace")
file(GLOB TUTRACE_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimisation of the core, which is built without it.
pybind11_add_module(_tutrace NO_EXTRAS ${TUTRACE_PYTHON_SOURCES})
target_link_libraries(_tutrace PRIVATE tutrace_cli_run tutrace_core tutrace_warnings)
set_target_properties(_tutrace PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${TUTRACE_PYTHON_PACKAGE_DIR}")

# The package's Python files, copied beside the extension whenever they change.
file(GLOB TUTRACE_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tutrace/*)
set(TUTRACE_PYTHON_COPIES)
foreach(file ${TUTRACE_PYTHON_FILES})
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${TUTRACE_PYTHON_PACKAGE_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${TUTRACE_PYTHON_PACKAGE_DIR}/${name}
    DEPENDS ${file})
  list(APPEND TUTRACE_PYTHON_COPIES ${TUTRACE_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(tutrace_python ALL DEPENDS ${TUTRACE_PYTHON_COPIES} _tutrace)

if(TUTRACE_BUILD_TESTS)
  add_test(NAME Python.Pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(Python.Pytest PROPERTIES TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;TUTRACE_CLI=$<TARGET_FILE:tutrace>;TUTRACE_SOURCE_DIR=${PROJECT_SOURCE_DIR};TUTRACE_BUILD_DIR=${PROJECT_BINARY_DIR};TUTRACE_REAL_DATA_DIR=${TUTRACE_REAL_DATA}")
endif()
