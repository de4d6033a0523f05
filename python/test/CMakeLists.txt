# pytest suites of the Python module, one ctest test per file, run with the interpreter the
# module was built for. The suites that drive scenarios in closed loop carry the label
# closed_loop (as the C++ drives do).
add_executable(mpcb_python_reference reference_solve.cpp)
target_link_libraries(mpcb_python_reference PRIVATE mpcb_sim_mpc mpcb_builder)

# The C++ extension the extension test installs: the SpeedZone type and rule of examples/speed_zone.
pybind11_add_module(mpcb_python_speed_zone MODULE ${PROJECT_SOURCE_DIR}/examples/python/speed_zone_module.cpp)
target_include_directories(mpcb_python_speed_zone PRIVATE ${PROJECT_SOURCE_DIR}/python)
target_link_libraries(mpcb_python_speed_zone PRIVATE speed_zone)
target_link_options(mpcb_python_speed_zone PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(mpcb_python_speed_zone PROPERTIES OUTPUT_NAME speed_zone_primitives
                      LIBRARY_OUTPUT_DIRECTORY ${MPCB_PYTHON_DIR})

set(mpcb_python_test_env
    PYTHONPATH=${MPCB_PYTHON_DIR}
    PYTHONDONTWRITEBYTECODE=1
    MPLBACKEND=Agg
    MPCB_REFERENCE_SOLVE=$<TARGET_FILE:mpcb_python_reference>
    MPCB_CLI=$<TARGET_FILE:mpcb>
    MPCB_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    MPCB_TEST_OUT=${CMAKE_CURRENT_BINARY_DIR}/out)

function(mpcb_python_test name)
  cmake_parse_arguments(arg "" "" "LABELS" ${ARGN})
  add_test(NAME python.${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py)
  set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${mpcb_python_test_env}")
  if(arg_LABELS)
    set_tests_properties(python.${name} PROPERTIES LABELS "${arg_LABELS}")
  endif()
endfunction()

mpcb_python_test(problem)
mpcb_python_test(values)
mpcb_python_test(errors)
mpcb_python_test(builder)
mpcb_python_test(extension)
mpcb_python_test(gil)
mpcb_python_test(refcount)
mpcb_python_test(batch LABELS closed_loop)

# The examples (examples/python/), each writing its PNG.
add_test(NAME python.example_plan
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/plan.py
                 --out ${CMAKE_CURRENT_BINARY_DIR}/out/plan.png)
add_test(NAME python.example_batch
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/batch.py --drives 1 --jobs 2
                 --out ${CMAKE_CURRENT_BINARY_DIR}/out/batch.png)
set_tests_properties(python.example_plan python.example_batch PROPERTIES ENVIRONMENT "${mpcb_python_test_env}")
set_tests_properties(python.example_batch PROPERTIES LABELS closed_loop)

# cmake --install puts a package that imports on its own (into a prefix under the build tree).
set(install_prefix ${CMAKE_CURRENT_BINARY_DIR}/install)
add_test(NAME python.install COMMAND ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${install_prefix})
add_test(NAME python.import_installed
         COMMAND ${Python3_EXECUTABLE} -c
                 "import sys, mpcbuilder as mb; assert mb.__file__.startswith(sys.argv[1]), mb.__file__; print(mb.compose('KBM LK CS'))"
                 ${install_prefix})
set_tests_properties(python.install PROPERTIES FIXTURES_SETUP python_installed)
set_tests_properties(python.import_installed PROPERTIES FIXTURES_REQUIRED python_installed
                     ENVIRONMENT "PYTHONPATH=${install_prefix}/${MPCB_PYTHON_INSTALL_DIR};PYTHONDONTWRITEBYTECODE=1"
                     PASS_REGULAR_EXPRESSION "mpcbuilder.Problem KBM")
