# Scenario: geometry, the scenario model, its file parser and built-in suite, the obstacle map, the one
# conservative footprint sweep, trajectories, solution files, the validator and SVG pictures. No OMPL:
# `junction validate` needs nothing else.
junction_add_part(scenario
  PUBLIC_LIBS junction::framework nlohmann_json::nlohmann_json
  PRIVATE_LIBS yaml-cpp Boost::headers pugixml::pugixml)
target_compile_definitions(junction_scenario PRIVATE JUNCTION_SCENARIO_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios"
  JUNCTION_SCENARIO_INSTALL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/junction/scenarios")
install(DIRECTORY scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/junction/scenarios OPTIONAL)
