# The junction command-line tool: one *Command.cpp per subcommand.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(junction ${cli_sources})
target_compile_definitions(junction PRIVATE JUNCTION_VERSION="${PROJECT_VERSION}")
set_target_properties(junction PROPERTIES UNITY_BUILD ${JUNCTION_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE ${JUNCTION_UNITY_BATCH})
target_link_libraries(junction PRIVATE junction::study junction::optimizers junction::problems junction::lattice_problem
                                       junction::planners CLI11::CLI11 nlohmann_json::nlohmann_json yaml-cpp junction_warnings)
if(TARGET junction_study_mpi)
  target_link_libraries(junction PRIVATE junction::study_mpi)
  target_compile_definitions(junction PRIVATE JUNCTION_HAVE_MPI)
endif()
install(TARGETS junction RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
