# Lattice: the triangular lattice roadmap of each robot around its reference path (Parque, Eqs. 2-5),
# the composite (tensor-product) roadmap of all robots and its cached conflicts. No OMPL.
junction_add_part(lattice PUBLIC_LIBS junction::scenario Boost::headers)
