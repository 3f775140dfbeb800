# The Python module against the CLI (pytest from Debian, /usr/bin/python3), when it is built.
if(NOT TARGET telos_python)
  return()
endif()
set(_telos_python_env
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
    "TELOS_CLI=$<TARGET_FILE:telos>"
    "TELOS_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "PYTHONDONTWRITEBYTECODE=1")
foreach(_area trial inference robot databases docs_example)
  add_test(NAME python.bindings_${_area}
           COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${_area}.py
                   --basetemp=${CMAKE_CURRENT_BINARY_DIR}/tmp_${_area})
  set_tests_properties(python.bindings_${_area} PROPERTIES
                       ENVIRONMENT "${_telos_python_env}" TIMEOUT 180)
endforeach()
