/* -*- c++ -*- ----------------------------------------------------------
   granlube: internal fix NEIGH_HISTORY/HERTZ_SJKR, the contact-history store
   of pair hertz/sjkr (created by the pair style, not by users).

   Stock FixNeighHistory::write_restart() re-copies history from the neighbor
   list, but the write_restart command has just migrated atoms and rebuilt
   ghosts, so that list no longer matches the atoms: under MPI part of the
   history lands on wrong partners or is lost. Between runs the per-atom copy
   made by post_run() is current and travelled with the atoms, so it is
   written as is.
------------------------------------------------------------------------- */

#ifndef LMP_FIX_NEIGH_HISTORY_HERTZ_SJKR_H
#define LMP_FIX_NEIGH_HISTORY_HERTZ_SJKR_H

#include "fix_neigh_history.h"

namespace LAMMPS_NS {

class FixNeighHistoryHertzSJKR : public FixNeighHistory {
 public:
  FixNeighHistoryHertzSJKR(class LAMMPS *, int, char **);
  void write_restart(FILE *) override;
};

}    // namespace LAMMPS_NS

#endif
