/* -*- c++ -*- ----------------------------------------------------------
   granlube: pair style hertz/sjkr/omp, the OpenMP variant of hertz/sjkr
   (LAMMPS' OPENMP conventions: -sf omp or the /omp name, package omp N).
   Needs a LAMMPS built with PKG_OPENMP (its ThrOMP classes).
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_HERTZ_SJKR_OMP_H
#define LMP_PAIR_HERTZ_SJKR_OMP_H

#include "pair_hertz_sjkr.h"
#include "thr_omp.h"

#include <vector>

namespace LAMMPS_NS {

class PairHertzSJKROMP : public PairHertzSJKR, public ThrOMP {
 public:
  PairHertzSJKROMP(class LAMMPS *);
  void compute(int, int) override;
  double memory_usage() override;

 private:
  std::vector<int> bounds;    // thread t runs ilist[bounds[t]..bounds[t+1])
};

}    // namespace LAMMPS_NS

#endif
