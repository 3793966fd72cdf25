# One Catch2 executable per part (tests/<part>/*.cpp), each linked with Debian's compiled Catch2 main.
find_package(Catch2 REQUIRED)
include(Catch)

function(junction_add_tests part)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${part} ${sources})
  target_link_libraries(test_${part} PRIVATE Catch2::Catch2WithMain junction_warnings ${ARGN})
  target_include_directories(test_${part} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(test_${part} PRIVATE JUNCTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                  JUNCTION_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set_target_properties(test_${part} PROPERTIES UNITY_BUILD ${JUNCTION_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE ${JUNCTION_UNITY_BATCH})
  # -w NoTests: a name that Catch2 cannot match back (a ";" cuts it in CMake) fails instead of passing empty.
  catch_discover_tests(test_${part} TEST_PREFIX "${part}: " EXTRA_ARGS -w NoTests)
endfunction()

# Plugins for the loader tests (see plugins/TestPlugins.cpp).
set(test_plugin_names good abi throws duplicate noentry zero segv abort segvload throwing)
set(test_plugin_defs "")
foreach(kind RANGE 9)
  list(GET test_plugin_names ${kind} plugin)
  add_library(test_plugin_${plugin} MODULE plugins/TestPlugins.cpp)
  target_compile_definitions(test_plugin_${plugin} PRIVATE TEST_PLUGIN_KIND=${kind})
  target_link_libraries(test_plugin_${plugin} PRIVATE junction::framework junction_warnings)
  string(TOUPPER ${plugin} upper)
  list(APPEND test_plugin_defs "TEST_PLUGIN_${upper}=\"$<TARGET_FILE:test_plugin_${plugin}>\"")
endforeach()

junction_add_tests(framework junction::framework junction::study junction::optimizers yaml-cpp)
if(TARGET test_framework)
  target_compile_definitions(test_framework PRIVATE ${test_plugin_defs})
  foreach(plugin ${test_plugin_names})
    add_dependencies(test_framework test_plugin_${plugin})
  endforeach()
endif()
junction_add_tests(optimizers junction::optimizers junction::problems)
junction_add_tests(problems junction::problems)
# Each layer's tests link that layer only, so a test cannot lean on a layer above it.
junction_add_tests(scenario junction::scenario)
junction_add_tests(lattice junction::lattice)
junction_add_tests(planners junction::lattice_problem yaml-cpp nlohmann_json::nlohmann_json)
junction_add_tests(studies junction::study junction::optimizers junction::problems junction::lattice_problem yaml-cpp
                   nlohmann_json::nlohmann_json)
# Studies on MPI ranks, where the MPI runner was built and mpirun is there to start it.
if(TARGET junction_study_mpi AND MPIEXEC_EXECUTABLE)
  junction_add_tests(mpi junction::study yaml-cpp nlohmann_json::nlohmann_json)
  target_compile_definitions(test_mpi PRIVATE JUNCTION_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(test_mpi junction)
endif()
junction_add_tests(cli nlohmann_json::nlohmann_json)
if(TARGET test_cli)
  add_dependencies(test_cli junction)
  # The reliability tests run junction with the misbehaving plugins.
  target_compile_definitions(test_cli PRIVATE ${test_plugin_defs})
  foreach(plugin ${test_plugin_names})
    add_dependencies(test_cli test_plugin_${plugin})
  endforeach()
endif()

# The out-of-tree plugin example, built against an installed Junction.
add_test(NAME "install: plugin built out of tree against the installed package"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/plugin_out_of_tree.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
add_test(NAME "install: planner plugin built out of tree, run by junction compare"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/planner_plugin_out_of_tree.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
# The layers of docs/architecture.md: no include runs up a layer; the lower layers link no OMPL.
add_test(NAME "architecture: no include runs up a layer, scenario and lattice link no OMPL"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})

# The viewer in a real browser: solve paper-6, load plan.html in headless Chromium (skips, exit 77,
# only where chromium cannot run), check the drawn poses at three times; screenshots in viewer/.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME "viewer: plan.html in headless Chromium draws the trajectories' poses, fetches nothing"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer_test.sh $<TARGET_FILE:junction> ${Python3_EXECUTABLE}
                   ${CMAKE_CURRENT_SOURCE_DIR}/viewer ${PROJECT_BINARY_DIR}/viewer)
  set_tests_properties("viewer: plan.html in headless Chromium draws the trajectories' poses, fetches nothing"
                       PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
  add_test(NAME "viewer: compare and study folders side by side on one clock in headless Chromium"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer_folders_test.sh $<TARGET_FILE:junction>
                   ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer ${PROJECT_BINARY_DIR}/viewer-folders)
  set_tests_properties("viewer: compare and study folders side by side on one clock in headless Chromium"
                       PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
  # Legible pictures: the WCAG contrast of every text of every kind of picture and chart.
  add_test(NAME "pictures: every text of the pictures and charts has a WCAG contrast of at least 4.5"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer/contrast_test.sh $<TARGET_FILE:junction>
                   ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer ${PROJECT_BINARY_DIR}/contrast)
  set_tests_properties("pictures: every text of the pictures and charts has a WCAG contrast of at least 4.5"
                       PROPERTIES TIMEOUT 120)
endif()

# The Python module: pytest from Debian, and the optimizer conformance suite on a Python optimizer.
if(TARGET junction_python)
  add_test(NAME "python: pytest tests/python"
           COMMAND ${CMAKE_COMMAND} -E env "PYTHONPATH=${JUNCTION_PYTHON_DIR}:${PROJECT_SOURCE_DIR}/examples/python"
                   ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties("python: pytest tests/python" PROPERTIES TIMEOUT 300)
  add_executable(test_python_conformance optimizers/test_conformance.cpp python/PythonConformance.cpp)
  target_link_libraries(test_python_conformance PRIVATE Catch2::Catch2WithMain junction_warnings junction::optimizers
                                                        junction::problems pybind11::embed)
  target_include_directories(test_python_conformance PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(test_python_conformance PRIVATE JUNCTION_TEST_OPTIMIZERS=registerPythonOptimizers
                             JUNCTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}" JUNCTION_PYTHON_DIR="${JUNCTION_PYTHON_DIR}")
  add_dependencies(test_python_conformance junction_python)
  add_test(NAME "python: the optimizer conformance suite on examples/python/pyde.py"
           COMMAND test_python_conformance "[conformance]")
endif()

# Every example program, on a small budget (docs/examples.md).
if(JUNCTION_BUILD_EXAMPLES)
  set(example_out ${PROJECT_BINARY_DIR}/examples-out)
  file(MAKE_DIRECTORY ${example_out})
  add_test(NAME "examples: solve (C++) plans paper-3 with RADES and validates the file"
           COMMAND example_solve paper-3 20 ${example_out}/solution.json)
  add_test(NAME "examples: compare (C++) benchmarks dRRT*, PP and RRTConnect with ompl::tools::Benchmark"
           COMMAND example_compare paper-3 0.5 1 ${example_out}/compare.log)
  add_test(NAME "examples: compare (C++) with OMPL's PathSimplifier on (it used to segfault)"
           COMMAND example_compare paper-3 0.5 1 ${example_out}/compare-simplified.log simplify)
  add_test(NAME "examples: custom-problem (C++) registers a problem and solves it"
           COMMAND example_custom_problem 2000)
  if(TARGET junction_python)
    set(example_env "PYTHONPATH=${JUNCTION_PYTHON_DIR}:${PROJECT_SOURCE_DIR}/examples/python")
    add_test(NAME "examples: python solve_and_plot.py"
             COMMAND ${CMAKE_COMMAND} -E env ${example_env} MPLCONFIGDIR=${example_out}/mpl ${Python3_EXECUTABLE}
                     ${PROJECT_SOURCE_DIR}/examples/python/solve_and_plot.py paper-3 20 ${example_out}/plan.png)
    add_test(NAME "examples: python de_vs_rades.py (a Python DE beside RADES in a study)"
             COMMAND ${CMAKE_COMMAND} -E env ${example_env} ${Python3_EXECUTABLE}
                     ${PROJECT_SOURCE_DIR}/examples/python/de_vs_rades.py ${example_out}/de-vs-rades 100 5)
    add_test(NAME "examples: python paper_table.py (+/=/- from the study's records)"
             COMMAND ${CMAKE_COMMAND} -E env ${example_env} ${Python3_EXECUTABLE}
                     ${PROJECT_SOURCE_DIR}/examples/python/paper_table.py ${example_out}/de-vs-rades)
    set_tests_properties("examples: python de_vs_rades.py (a Python DE beside RADES in a study)"
                         PROPERTIES FIXTURES_SETUP de_vs_rades)
    set_tests_properties("examples: python paper_table.py (+/=/- from the study's records)"
                         PROPERTIES FIXTURES_REQUIRED de_vs_rades)
  endif()
endif()

# Fuzz targets and the replay of their committed inputs (tests/fuzz/, docs/reliability.md).
add_subdirectory(fuzz)
