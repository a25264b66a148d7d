/* -*- c++ -*- ----------------------------------------------------------
   granlube: compute coverage/atom, a LAMMPS plugin style.
   Fraction of each sphere's surface covered by contacting spheres of group2.
------------------------------------------------------------------------- */

#ifndef LMP_COMPUTE_COVERAGE_ATOM_H
#define LMP_COMPUTE_COVERAGE_ATOM_H

#include "compute.h"

#include <string>

namespace LAMMPS_NS {

class ComputeCoverageAtom : public Compute {
 public:
  ComputeCoverageAtom(class LAMMPS *, int, char **);
  ~ComputeCoverageAtom() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void compute_peratom() override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

 private:
  enum class Area { PROJECTED, CAP };
  int nmax;
  std::string group2;    // looked up again at init: LAMMPS' group delete checks only group-ID
  int jgroupbit;
  int group2_bitmask();
  Area area;
  double *coverage;
  class NeighList *list;
  bool multi_checked;    // warn_unsearched_type_pairs() done this run
};

}    // namespace LAMMPS_NS

#endif
