# Scenario: geometry, the scenario model, its file parser and built-in suite, the obstacle map, the one
# conservative footprint sweep, trajectories, solution files, the validator and SVG pictures. No OMPL:
# `junction validate` needs nothing else.
junction_add_part(scenario
  PUBLIC_LIBS junction::framework nlohmann_json::nlohmann_json
  PRIVATE_LIBS yaml-cpp Boost::headers)
target_compile_definitions(junction_scenario PRIVATE JUNCTION_SCENARIO_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios"
  JUNCTION_SCENARIO_INSTALL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/junction/scenarios")
install(DIRECTORY scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/junction/scenarios OPTIONAL)
# The viewer's page template (viewer/plan.html) is a source file, embedded at build time.
set(viewer_header ${CMAKE_CURRENT_BINARY_DIR}/generated/ViewerTemplate.h)
add_custom_command(OUTPUT ${viewer_header}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/viewer/plan.html -DOUTPUT=${viewer_header}
          -DNAME=kViewerTemplate -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/plan.html ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding the viewer template")
target_sources(junction_scenario PRIVATE ${viewer_header})
target_include_directories(junction_scenario PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
