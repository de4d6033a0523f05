# The Python module mpcbuilder (docs/python.md): the package python/mpcbuilder/ with the pybind11
# extension _core, assembled in build/python/mpcbuilder/ (PYTHONPATH=build/python) and installed
# by `cmake --install`.
#
# Built for Debian's /usr/bin/python3 (python3-dev, python3-numpy, python3-pytest from apt), not
# for whichever python3 comes first on PATH (a pyenv one has other headers and packages): set
# Python3_EXECUTABLE to build for another interpreter.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for and tested with")
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
# No link-time optimisation of the modules (pybind11's default): the libraries linked in are
# already optimised, and an LTO link of the module takes minutes on a shared machine.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
find_package(pybind11 2.10 CONFIG REQUIRED)

set(MPCB_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
set(MPCB_PYTHON_PACKAGE ${MPCB_PYTHON_DIR}/mpcbuilder)

pybind11_add_module(mpcb_python_core MODULE
  src/module.cpp src/configuration.cpp src/problem.cpp src/compose.cpp src/solver.cpp
  src/observation.cpp src/builder.cpp src/batch.cpp src/arrays.cpp src/json_to_python.cpp
  # summary.json as `mpcb run` writes and reads it (the CLI's file, not a library of its own)
  ${PROJECT_SOURCE_DIR}/apps/summary_file.cpp)
target_include_directories(mpcb_python_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mpcb_python_core PRIVATE mpcb_sim_mpc mpcb_builder mpcb_report nlohmann_json::nlohmann_json)
# The libraries linked in stay private to the module (a C++ extension module links its own copy).
target_link_options(mpcb_python_core PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(mpcb_python_core PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${MPCB_PYTHON_PACKAGE})

# The pure-Python part of the package, beside _core in the build tree.
set(mpcb_python_files __init__.py _core.pyi py.typed)
foreach(f ${mpcb_python_files})
  configure_file(mpcbuilder/${f} ${MPCB_PYTHON_PACKAGE}/${f} COPYONLY)
endforeach()

# cmake --install: into the interpreter's site directory under the prefix
# (/usr/local/lib/python3.11/dist-packages for Debian's python3 and the default prefix).
set(MPCB_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where cmake --install puts the package mpcbuilder (relative to the prefix)")
install(TARGETS mpcb_python_core LIBRARY DESTINATION ${MPCB_PYTHON_INSTALL_DIR}/mpcbuilder)
foreach(f ${mpcb_python_files})
  install(FILES mpcbuilder/${f} DESTINATION ${MPCB_PYTHON_INSTALL_DIR}/mpcbuilder)
endforeach()

add_subdirectory(test)
