# Problems: the analytic test suite (no OMPL).
junction_add_part(problems PUBLIC_LIBS junction::framework Eigen3::Eigen)

# The paper's problem on top of the planners: x = (b_i, h_i) -> lattices -> dRRT* -> cost.
add_subdirectory(lattice)
