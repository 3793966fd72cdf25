# The scenario and lattice layers need no OMPL; they are libraries of their own below this one.
add_subdirectory(scenario)
add_subdirectory(lattice)

# Planners: OMPL state spaces and checkers of a scenario, the one centralized problem every planner
# plans on, dRRT*, prioritized planning, reference paths, the planner registry and the comparison
# (cells of the study layer's one runner).
junction_add_part(planners
  PUBLIC_LIBS junction::lattice junction::scenario junction::study junction::framework ${OMPL_LIBRARIES}
              Boost::filesystem
  PRIVATE_LIBS nlohmann_json::nlohmann_json)
target_include_directories(junction_planners SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
