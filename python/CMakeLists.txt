# The Python module `laden` (README, "Python"): the compiled extension _laden
# (pybind11) over laden_run, and the package laden/ around it, laid out in
# <build>/python/laden so that PYTHONPATH=<build>/python imports it.

# The interpreter: Python3_EXECUTABLE when given, else the first python3 on
# the PATH that imports numpy (the package returns numpy arrays).
if(NOT Python3_EXECUTABLE)
  function(laden_python_imports_numpy result candidate)
    execute_process(COMMAND ${candidate} -c "import numpy" RESULT_VARIABLE failed OUTPUT_QUIET ERROR_QUIET)
    if(failed)
      set(${result} FALSE PARENT_SCOPE)
    endif()
  endfunction()
  find_program(LADEN_PYTHON NAMES python3 VALIDATOR laden_python_imports_numpy)
  if(LADEN_PYTHON)
    set(Python3_EXECUTABLE ${LADEN_PYTHON})
  endif()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)  # after Python3: pybind11 builds for that interpreter

set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/laden)
pybind11_add_module(_laden laden_module.cpp)
target_link_libraries(_laden PRIVATE laden_run)
target_compile_definitions(_laden PRIVATE LADEN_VERSION="${PROJECT_VERSION}")
set_target_properties(_laden PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The package's Python files next to the extension (copied again when one changes).
file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/laden/*.py)
foreach(source ${package_sources})
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${package_dir}/${name} COPYONLY)
endforeach()

# Installed as Debian lays out Python packages: <prefix>/lib/python3/dist-packages
# is on the system interpreter's path for the prefix /usr (for another
# prefix, put that folder on PYTHONPATH).
set(LADEN_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Folder, relative to the install prefix, that receives the Python package laden")
install(TARGETS _laden LIBRARY DESTINATION ${LADEN_PYTHON_INSTALL_DIR}/laden)
install(FILES ${package_sources} DESTINATION ${LADEN_PYTHON_INSTALL_DIR}/laden)

# python/tests/test_*.py, one ctest each (label python), run by pytest with the
# package of this build, the laden program (to compare with) and the source
# folder (cases/). Each test writes only into pytest's tmp_path; no cache, no
# byte code in the source tree.
if(LADEN_BUILD_TESTS)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file ${python_tests})
    get_filename_component(name ${test_file} NAME_WE)
    add_test(NAME python.${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
    set_tests_properties(python.${name} PROPERTIES LABELS python
      ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1;OMP_NUM_THREADS=1;LADEN_BINARY=$<TARGET_FILE:laden>;LADEN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
endif()
