# The lattice-roadmap problem (Parque, Eq. 1), the solve use case and the optimizer-driven planner.
junction_add_part(lattice_problem PUBLIC_LIBS junction::planners junction::framework)
