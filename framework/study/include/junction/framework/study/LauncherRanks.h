#pragma once
// How many ranks the process was started with, read from the MPI launcher's environment, so that a
// plain run never initializes MPI and a build without MPI can say why it refuses (docs/studies.md).

#include <cstddef>

namespace junction
{
    /** The world size mpirun (OMPI_COMM_WORLD_SIZE, PMI_SIZE) or srun (SLURM_STEP_NUM_TASKS) set for
        this process; 1 when started otherwise. */
    std::size_t launcherRanks();
} // namespace junction
