/* granlube: internal contact-history fix of pair hertz/sjkr (see the header) */

#include "fix_neigh_history_hertz_sjkr.h"

#include "comm.h"
#include "update.h"

using namespace LAMMPS_NS;

FixNeighHistoryHertzSJKR::FixNeighHistoryHertzSJKR(LAMMPS *lmp, int narg, char **arg) :
    FixNeighHistory(lmp, narg, arg)
{
}

void FixNeighHistoryHertzSJKR::write_restart(FILE *fp)
{
  // during a run (periodic restart output) the neighbor list is current
  if (update->whichflag != 0) pre_exchange();
  if (comm->me == 0) {
    int size = 0;
    fwrite(&size, sizeof(int), 1, fp);
  }
}
