/* -*- c++ -*- ----------------------------------------------------------
   granlube: the computes count contacts from an occasional neighbor list.
   LAMMPS rebuilds it only when the pair lists are rebuilt, and in between
   spheres close in by up to the skin, so the list (and the ghosts) must
   reach 2 R_max + skin: the pair style's cutoff must cover 2 R_max. A shorter
   one (e.g. pair_style zero 0.8 for d = 1) would leave contacts out and
   the counts silently low, so they stop instead. Pairs that neigh_modify
   exclude or include drops are missing from every list: a warning says so.
------------------------------------------------------------------------- */

#ifndef LMP_GRANLUBE_COMPUTE_CONTACT_RANGE_H
#define LMP_GRANLUBE_COMPUTE_CONTACT_RANGE_H

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "neighbor.h"
#include "pointers.h"

namespace LAMMPS_NS {
namespace granlube_detail {

  // the largest spheres' contact distance plus the skin must fit the list
  inline void check_contact_range(LAMMPS *lmp, const char *style)
  {
    double rmax = 0.0, rmax_all = 0.0;
    for (int i = 0; i < lmp->atom->nlocal; i++) rmax = MAX(rmax, lmp->atom->radius[i]);
    MPI_Allreduce(&rmax, &rmax_all, 1, MPI_DOUBLE, MPI_MAX, lmp->world);
    const double range = lmp->neighbor->cutneighmax;
    const double skin = lmp->neighbor->skin;
    // relative slack: cutoff + skin and 2 R_max + skin may round apart
    if (2.0 * rmax_all + skin > range * (1.0 + 1e-12))
      lmp->error->all(FLERR,
                      "Compute {}: the neighbor list reaches {:.6g}, less than the contact "
                      "distance {:.6g} of the largest spheres plus the skin {:.6g}, and would "
                      "miss contacts between list builds (the pair style's cutoff must cover "
                      "2 x the largest radius)",
                      style, range, 2.0 * rmax_all, skin);
  }

  // at init, before Neighbor::init updates its own exclude flag
  inline void warn_dropped_pairs(LAMMPS *lmp, const char *style)
  {
    const Neighbor *neighbor = lmp->neighbor;
    if (lmp->comm->me != 0) return;
    if (neighbor->nex_type + neighbor->nex_group + neighbor->nex_mol > 0)
      lmp->error->warning(FLERR,
                          "Compute {}: neigh_modify exclude removes pairs from its neighbor list "
                          "too; their contacts are not counted",
                          style);
    if (neighbor->includegroup)
      lmp->error->warning(FLERR,
                          "Compute {}: neigh_modify include leaves atoms outside its group out of "
                          "the neighbor list; their contacts are not counted",
                          style);
  }

}    // namespace granlube_detail
}    // namespace LAMMPS_NS

#endif
