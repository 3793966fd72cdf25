# The core contracts (Problem, ObservedProblem, Optimizer, Params, Spec, Registry, plugins, Rng,
# atomic files). No OMPL here.
junction_add_part(framework PRIVATE_LIBS yaml-cpp ${CMAKE_DL_LIBS})
# Experiments on top of the contracts: study files, the runner, results, statistics. framework
# never includes it.
junction_add_part(study FOLDER study PUBLIC_LIBS junction::framework
                  PRIVATE_LIBS yaml-cpp nlohmann_json::nlohmann_json Boost::headers)
target_compile_definitions(junction_study PRIVATE JUNCTION_VERSION="${PROJECT_VERSION}") # quoted in reports
# Studies across machines: the cell runner over MPI ranks, built when CMake finds MPI (optional).
option(JUNCTION_MPI "build the MPI study runner when MPI is found" ON)
if(JUNCTION_MPI)
  set(MPI_CXX_SKIP_MPICXX ON) # the C API only: MPI's C++ bindings are deprecated
  find_package(MPI COMPONENTS CXX)
endif()
if(MPI_CXX_FOUND)
  junction_add_part(study_mpi FOLDER study/mpi PUBLIC_LIBS junction::study PRIVATE_LIBS MPI::MPI_CXX)
endif()
