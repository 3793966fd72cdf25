# The Python module `junction` (docs/python.md), built with pybind11 against Debian's /usr/bin/python3
# (its numpy, pytest and matplotlib). It lands in <build>/python, importable with PYTHONPATH set there.
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "Python bindings: off (needs python3-dev and pybind11-dev, scripts/packages.txt)")
  return()
endif()

pybind11_add_module(junction_python MODULE NO_EXTRAS src/Module.cpp src/PythonComponents.cpp)
set_target_properties(junction_python PROPERTIES OUTPUT_NAME junction LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python
                                                 INSTALL_RPATH "$ORIGIN/../..")
target_link_libraries(junction_python PRIVATE junction::study junction::optimizers junction::problems
                                              junction::lattice_problem junction::planners junction_warnings)
set(JUNCTION_PYTHON_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "where the built module is")
install(TARGETS junction_python LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
