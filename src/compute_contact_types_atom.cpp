/* ----------------------------------------------------------------------
   granlube: compute contact/types/atom (see doc/compute_contact_types.rst).
   The counting pass is ComputeContactTypes::tally(); this style publishes
   the per-atom array only.
------------------------------------------------------------------------- */

#include "compute_contact_types_atom.h"

using namespace LAMMPS_NS;

ComputeContactTypesAtom::ComputeContactTypesAtom(LAMMPS *lmp, int narg, char **arg) :
    ComputeContactTypes(lmp, narg, arg)
{
  scalar_flag = array_flag = 0;
  extscalar = extarray = 0;
  peratom_flag = 1;
  size_peratom_cols = ntypes + 1;
  comm_reverse = ntypes + 1;
}
