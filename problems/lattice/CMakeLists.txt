# The lattice-roadmap problem (Parque, Eq. 1), the solve use case, the optimizer-driven planner and
# the lattice figures of a study report.
junction_add_part(lattice_problem PUBLIC_LIBS junction::planners junction::study junction::framework)
