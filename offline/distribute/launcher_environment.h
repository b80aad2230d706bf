#pragma once
// Whether an MPI launcher started this process, from the variables launchers set (Open MPI's
// mpirun, PMIx, and the PMI of MPICH/Slurm). Read before MPI_Init so that a plain run never
// initialises MPI (a singleton init is slow and, with Open MPI, starts helper daemons).

namespace lfm {

bool launchedByMpi();

}  // namespace lfm
