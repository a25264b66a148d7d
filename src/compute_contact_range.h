/* -*- c++ -*- ----------------------------------------------------------
   granlube: the computes count contacts from a neighbor list sized by the
   pair style's cutoff. A cutoff shorter than the contact distance (e.g.
   pair_style zero 0.1) would leave contacts out of the list and the counts
   silently low, so they stop instead.
------------------------------------------------------------------------- */

#ifndef LMP_GRANLUBE_COMPUTE_CONTACT_RANGE_H
#define LMP_GRANLUBE_COMPUTE_CONTACT_RANGE_H

#include "atom.h"
#include "error.h"
#include "neighbor.h"
#include "pointers.h"

namespace LAMMPS_NS {
namespace granlube_detail {

  // the largest sphere's contact distance 2 R_max must fit the neighbor cutoff
  inline void check_contact_range(LAMMPS *lmp, const char *style)
  {
    double rmax = 0.0, rmax_all = 0.0;
    for (int i = 0; i < lmp->atom->nlocal; i++) rmax = MAX(rmax, lmp->atom->radius[i]);
    MPI_Allreduce(&rmax, &rmax_all, 1, MPI_DOUBLE, MPI_MAX, lmp->world);
    const double range = lmp->neighbor->cutneighmax;
    if (2.0 * rmax_all > range)
      lmp->error->all(FLERR,
                      "Compute {}: the neighbor list reaches {:.6g}, less than the contact "
                      "distance {:.6g} of the largest spheres, and would miss contacts (the "
                      "pair style's cutoff plus the skin must cover 2 x the largest radius)",
                      style, range, 2.0 * rmax_all);
  }

}    // namespace granlube_detail
}    // namespace LAMMPS_NS

#endif
