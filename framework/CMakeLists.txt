# The core contracts (Problem, ObservedProblem, Optimizer, Params, Spec, Registry, plugins, Rng,
# atomic files). No OMPL here.
junction_add_part(framework PRIVATE_LIBS yaml-cpp ${CMAKE_DL_LIBS})
# Experiments on top of the contracts: study files, the runner, results, statistics. framework
# never includes it.
junction_add_part(study FOLDER study PUBLIC_LIBS junction::framework
                  PRIVATE_LIBS yaml-cpp nlohmann_json::nlohmann_json Boost::headers)
target_compile_definitions(junction_study PRIVATE JUNCTION_VERSION="${PROJECT_VERSION}") # quoted in reports
