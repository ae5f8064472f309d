// liggghts-rough: the stock LIGGGHTS driver (same command line, same input language, all stock
// styles) with the rough-surface contact models registered by the linked model library.
#include <mpi.h>

#include <cstdio>
#include <cstring>

#include "input.h"
#include "lammps.h"
#include "rough_models_registry.h"

int main(int argc, char **argv) {
  MPI_Init(&argc, &argv);
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "-h") || !std::strcmp(argv[i], "-help")) {
      int rank = 0;
      MPI_Comm_rank(MPI_COMM_WORLD, &rank);
      if (rank == 0)
        std::printf(
            "\nliggghts-rough: LIGGGHTS with the rough-surface contact models\n"
            "* Rough contact models for pair gran and fix wall/gran:\n  %s\n"
            "* Registered combinations:\n  %s\n\n",
            liggghts_rough::model_names_text().c_str(),
            liggghts_rough::supported_combinations_text("\n  ").c_str());
    }
  LAMMPS_NS::LAMMPS *lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
  lmp->input->file();
  delete lmp;
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return 0;
}
