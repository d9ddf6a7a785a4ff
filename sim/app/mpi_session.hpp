#pragma once
// MPI for the commands that share runs across processes (sweep, stress): under
// mpirun (OpenMPI), rank r of n takes the runs whose index is r mod n; run
// plainly it is rank 0 of 1 and needs no MPI at all.

#include <mpi.h>

#include <cstdlib>

namespace soarsim::app {

/// MPI_Init_thread when started by mpirun; MPI_Finalize at the end.
struct Mpi {
  int rank = 0, size = 1;
  bool active = false;
  Mpi() {
    // Only under mpirun: a plain run needs no MPI at all.
    if (std::getenv("OMPI_COMM_WORLD_SIZE") == nullptr && std::getenv("PMI_SIZE") == nullptr) return;
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    active = true;
  }
  void barrier() const {
    if (active) MPI_Barrier(MPI_COMM_WORLD);
  }
  ~Mpi() {
    if (active) MPI_Finalize();
  }
};

}  // namespace soarsim::app
