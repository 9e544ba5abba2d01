// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/core/memory.hpp"

#include <cstdio>
#include <cstring>

namespace impactsph {

double NodeMemoryAvailable() {
  std::FILE *f = std::fopen("/proc/meminfo", "r");
  if (!f) return 0;
  char line[256];
  double kb = 0;
  while (std::fgets(line, sizeof line, f))
    if (std::strncmp(line, "MemAvailable:", 13) == 0) {
      std::sscanf(line + 13, "%lf", &kb);
      break;
    }
  std::fclose(f);
  return kb * 1024.0;
}

PetscErrorCode CheckMemoryFits(MPI_Comm comm, double particles, double bytes_per_particle,
                               const char *options) {
  PetscFunctionBeginUser;
  MPI_Comm node;
  PetscMPIInt size, node_ranks, node_rank;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  PetscCallMPI(MPI_Comm_split_type(comm, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node));
  PetscCallMPI(MPI_Comm_size(node, &node_ranks));
  PetscCallMPI(MPI_Comm_rank(node, &node_rank));
  PetscCallMPI(MPI_Comm_free(&node));
  const double need = particles * bytes_per_particle * node_ranks / size;  // this node's share
  const double have = node_rank == 0 ? NodeMemoryAvailable() : 0;
  int short_here = have > 0 && need > have, short_any = 0;  // decided by each node's first rank
  PetscCallMPI(MPI_Allreduce(&short_here, &short_any, 1, MPI_INT, MPI_MAX, comm));
  if (short_any) {
    double worst[2] = {short_here ? need : 0, short_here ? have : 0}, g[2];
    PetscCallMPI(MPI_Allreduce(worst, g, 2, MPI_DOUBLE, MPI_MAX, comm));
    SETERRQ(comm, PETSC_ERR_MEM,
            "the case holds about %.3g particles (%s): about %.3g GiB per node at %.0f bytes per "
            "particle, more than the %.3g GiB "
            "available on a node of this run (MemAvailable); use more nodes or a coarser case",
            particles, options, g[0] / 1073741824.0, bytes_per_particle, g[1] / 1073741824.0);
  }
  PetscFunctionReturn(0);
}

}  // namespace impactsph
