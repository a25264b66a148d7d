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

#include <cmath>
#include <string>
#include <vector>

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

  // Under neighbor multi a collection pair is searched as far as its longest
  // type pair's cutoff plus the skin. A type pair the pair style gives less
  // reach than its spheres' contact distance plus the skin (a none pair of
  // pair_style hybrid; frozen types in a collection of their own) is not
  // searched: say which, once per run (the collection cutoffs exist only
  // after Neighbor::init, so this runs at the first evaluation).
  inline void warn_unsearched_type_pairs(LAMMPS *lmp, const char *style, bool &checked)
  {
    if (checked) return;
    checked = true;
    const Neighbor *neighbor = lmp->neighbor;
    if (neighbor->style != Neighbor::MULTI || neighbor->interval_collection_flag ||
        !neighbor->type2collection || !neighbor->cutcollectionsq)
      return;
    const int ntypes = lmp->atom->ntypes;
    std::vector<double> rmax(ntypes + 1, 0.0), rmax_all(ntypes + 1, 0.0);
    for (int i = 0; i < lmp->atom->nlocal; i++) {
      const int t = lmp->atom->type[i];
      rmax[t] = MAX(rmax[t], lmp->atom->radius[i]);
    }
    MPI_Allreduce(rmax.data(), rmax_all.data(), ntypes + 1, MPI_DOUBLE, MPI_MAX, lmp->world);
    std::string missed;
    for (int i = 1; i <= ntypes; i++)
      for (int j = i; j <= ntypes; j++) {
        if (!(rmax_all[i] > 0.0 && rmax_all[j] > 0.0)) continue;
        const double reach = sqrt(neighbor->cutcollectionsq[neighbor->type2collection[i]]
                                                           [neighbor->type2collection[j]]);
        const double need = rmax_all[i] + rmax_all[j] + neighbor->skin;
        if (reach * (1.0 + 1e-12) < need) missed += fmt::format(" {}-{}", i, j);
      }
    if (!missed.empty() && lmp->comm->me == 0)
      lmp->error->warning(FLERR,
                          "Compute {}: under neighbor multi the collections of type pair(s){} are "
                          "searched less far than their contact distance plus the skin; their "
                          "contacts are not counted (neighbor bin or a shared collection counts them)",
                          style, missed);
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
