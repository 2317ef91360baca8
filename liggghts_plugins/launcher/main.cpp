/* liggghts-agglo: drop-in replacement for /usr/bin/liggghts.
 *
 * The same main() as LIGGGHTS' (all command-line flags are parsed by LAMMPS
 * itself), linked against the agglo plugin, whose Modify-constructor hook
 * installs the project's styles in every LAMMPS instance (also after
 * `clear`).  With -h the plugin's styles are listed after the stock ones.
 */
#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "input.h"
#include "lammps.h"

#include "agglo_plugin.h"

using namespace LAMMPS_NS;

namespace {
void print_agglo_styles_at_exit() {
  int initialized = 0, finalized = 0, rank = 0;
  MPI_Initialized(&initialized);
  MPI_Finalized(&finalized);
  if (initialized && !finalized) MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) agglo_print_styles(stdout);
}
}  // namespace

int main(int argc, char **argv) {
  MPI_Init(&argc, &argv);
  // line-buffered even into a pipe: an error on one rank (error->one) prints its line and
  // aborts at once, and a fully buffered stdout lost the line with the abort
  std::setvbuf(stdout, 0, _IOLBF, BUFSIZ);
  agglo_register_contact_styles();
  for (int k = 1; k < argc; ++k)
    if (!std::strcmp(argv[k], "-h") || !std::strcmp(argv[k], "-help")) {
      // LAMMPS prints its help and exits inside the constructor
      std::atexit(print_agglo_styles_at_exit);
      break;
    }
  LAMMPS *lammps = new LAMMPS(argc, argv, MPI_COMM_WORLD);
  lammps->input->file();
  delete lammps;
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return 0;
}
