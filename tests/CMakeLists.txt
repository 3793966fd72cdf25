# One Catch2 executable per part (tests/<part>/*.cpp), sharing one compiled Catch2 main.
find_package(Catch2 REQUIRED)
include(Catch)
add_library(junction_catch_main OBJECT main.cpp)
target_link_libraries(junction_catch_main PUBLIC Catch2::Catch2)

function(junction_add_tests part)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${part} ${sources} $<TARGET_OBJECTS:junction_catch_main>)
  target_link_libraries(test_${part} PRIVATE Catch2::Catch2 junction_warnings ${ARGN})
  target_include_directories(test_${part} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(test_${part} PRIVATE JUNCTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                  JUNCTION_BINARY_DIR="${PROJECT_BINARY_DIR}")
  catch_discover_tests(test_${part} TEST_PREFIX "${part}: ")
endfunction()

# Plugins for the loader tests (see plugins/TestPlugins.cpp).
set(test_plugin_names good abi throws duplicate noentry zero segv abort segvload)
set(test_plugin_defs "")
foreach(kind RANGE 8)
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

# Fuzz targets and the replay of their committed inputs (tests/fuzz/, docs/reliability.md).
add_subdirectory(fuzz)
