# The Python module `telos` (docs/library.md): a pybind11 extension `telos._telos` over the static
# (position-independent) libraries, and the pure-Python package around it. After a build,
# PYTHONPATH=<build>/python makes `import telos` work for /usr/bin/python3; `cmake --install`
# puts the package under <prefix>/lib/python3/dist-packages.
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the module is built for")
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "telos: Python module: not built (install pybind11-dev python3-pybind11)")
  return()
endif()
message(STATUS "telos: Python module: built for ${Python_EXECUTABLE}")

set(TELOS_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/telos)
pybind11_add_module(telos_python MODULE NO_EXTRAS
  src/module.cpp
  src/bind_inference.cpp
  src/bind_robot.cpp
  src/bind_scenarios.cpp
  src/input_error.cpp
)
target_link_libraries(telos_python PRIVATE telos::scenarios telos::planners telos::models
                                           telos::core)
target_include_directories(telos_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(telos_python PRIVATE TELOS_VERSION="${PROJECT_VERSION}")
set_target_properties(telos_python PROPERTIES
  OUTPUT_NAME _telos
  LIBRARY_OUTPUT_DIRECTORY ${TELOS_PYTHON_DIR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
telos_warnings(telos_python)

# The pure-Python part, copied beside the extension (configure_file copies again on change).
foreach(file __init__.py databases.py trial.py)
  configure_file(telos/${file} ${TELOS_PYTHON_DIR}/${file} COPYONLY)
endforeach()

# lib/python3/dist-packages, not ${CMAKE_INSTALL_LIBDIR}: configured for the /usr prefix, GNUInstallDirs
# says lib/x86_64-linux-gnu, where Debian's Python does not look for modules.
set(TELOS_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "where `cmake --install` puts the Python package, below the prefix")
install(TARGETS telos_python LIBRARY DESTINATION ${TELOS_PYTHON_INSTALL_DIR}/telos
        COMPONENT python)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/telos/ DESTINATION ${TELOS_PYTHON_INSTALL_DIR}/telos
        COMPONENT python FILES_MATCHING PATTERN "*.py")
