# The example programs (docs/examples.md), built with the tree and each run by ctest on a small budget.
add_executable(example_solve solve/solve.cpp)
target_link_libraries(example_solve PRIVATE junction::lattice_problem junction::optimizers junction_warnings)
add_executable(example_compare compare/compare.cpp)
target_link_libraries(example_compare PRIVATE junction::planners junction::optimizers junction_warnings)
add_executable(example_custom_problem custom-problem/custom_problem.cpp)
target_link_libraries(example_custom_problem PRIVATE junction::framework junction::optimizers junction_warnings)
