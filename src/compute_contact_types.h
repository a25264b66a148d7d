/* -*- c++ -*- ----------------------------------------------------------
   granlube: compute contact/types and contact/types/atom, LAMMPS plugin
   styles. Contacts per type pair (global array) and their total (scalar);
   the /atom style gives per-atom typed coordination numbers instead. Two
   styles, because LAMMPS sizes a wildcard c_ID[*] by the global array when a
   compute has both, and a dump would lose per-atom columns.
------------------------------------------------------------------------- */

#ifndef LMP_COMPUTE_CONTACT_TYPES_H
#define LMP_COMPUTE_CONTACT_TYPES_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeContactTypes : public Compute {
 public:
  ComputeContactTypes(class LAMMPS *, int, char **);
  ~ComputeContactTypes() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  double compute_scalar() override;
  void compute_array() override;
  void compute_peratom() override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

 protected:
  int ntypes;
  int nmax;
  double **counts;        // per-atom: contacts with each type, then total
  double *local_matrix;   // flat ntypes x ntypes on this rank
  double **matrix;        // global
  class NeighList *list;
  bool multi_checked;    // warn_unsearched_type_pairs() done this run

  void tally(bool peratom);
};

}    // namespace LAMMPS_NS

#endif
