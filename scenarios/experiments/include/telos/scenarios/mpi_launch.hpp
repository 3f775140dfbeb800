#pragma once

namespace telos::scenarios {

/// True when this process was started by `mpirun` / `mpiexec` / `srun --mpi=…` (Open MPI's
/// `OMPI_COMM_WORLD_SIZE`, PMIx's `PMIX_RANK` or PMI's `PMI_RANK` is set). It reads only the
/// environment, so a program that links no MPI (the `telos` tool) can ask before it hands an
/// MPI sweep to a program that does (`telos-mpi-sweep`). A plain run never initialises MPI.
[[nodiscard]] bool launched_by_mpirun();

}  // namespace telos::scenarios
