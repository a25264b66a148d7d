/* -*- c++ -*- ----------------------------------------------------------
   granlube: the pair loop of hertz/sjkr, shared by the serial style and
   hertz/sjkr/omp. Runs ilist[iifrom..iito) and adds forces and torques into
   f and torque (the atom arrays, or a thread's own copies); tally(...) is
   called for the virial when evflag is set.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_HERTZ_SJKR_EVAL_H
#define LMP_PAIR_HERTZ_SJKR_EVAL_H

#include "pair_hertz_sjkr.h"

#include "atom.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "neigh_list.h"

#include <type_traits>

namespace LAMMPS_NS {

namespace granlube_detail {
// f(std::true_type) or f(std::false_type): a run-time switch as a template argument
template <class F> void with_constant(bool b, F &&f)
{
  if (b)
    f(std::true_type());
  else
    f(std::false_type());
}
}    // namespace granlube_detail

// The switches become template arguments, so that each loop is compiled
// without their branches. Without molecules the neighbor lists carry no
// special-bond bits, and the per-pair lookup of the factor goes.
template <class Tally>
void PairHertzSJKR::eval(int iifrom, int iito, double **f, double **torque, bool update_history,
                         Tally &&tally)
{
  using granlube_detail::with_constant;
  const bool special = atom->molecular != Atom::ATOMIC;
  with_constant(update_history, [&](auto update) {
    with_constant(tangential_reduce, [&](auto reduce) {
      with_constant(coulomb_strict, [&](auto strict) {
        with_constant(special, [&](auto bonds) {
          eval_loop<decltype(update)::value, decltype(reduce)::value, decltype(strict)::value,
                    decltype(bonds)::value>(iifrom, iito, f, torque, tally);
        });
      });
    });
  });
}

template <bool UPDATE_HISTORY, bool TANGENTIAL_REDUCE, bool STRICT, bool SPECIAL, class Tally>
void PairHertzSJKR::eval_loop(int iifrom, int iito, double **f, double **torque, Tally &tally)
{
  namespace gc = granlube::contact;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  const int freeze_bit = freeze_group_bit;
  const double *mrigid = fix_rigid ? mass_rigid : nullptr;
  // loop-local copies of members (the stores into f could alias them);
  // pc[stride * itype + jtype] is pair_constants(itype, jtype)
  const gc::PairConstants *pc = constants;
  const int stride = atom_ntypes + 1;
  const double dt_local = dt;
  double **x = atom->x;
  double **v = atom->v;
  double **omega = atom->omega;
  const double *radius = atom->radius;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double *special_lj = force->special_lj;

  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  int **firsttouch = fix_history->firstflag;
  double **firsthistory = fix_history->firstvalue;

  for (int ii = iifrom; ii < iito; ii++) {
    const int i = ilist[ii];
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2];
    const double radi = radius[i];
    const int itype = type[i];
    int *touch = firsttouch[i];
    double *allhistory = firsthistory[i];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];

    for (int jj = 0; jj < jnum; jj++) {
      int j = jlist[jj];
      const double factor_lj = SPECIAL ? special_lj[sbmask(j)] : 1.0;
      j &= NEIGHMASK;
      if (SPECIAL && factor_lj == 0.0) continue;

      const double delx = xi - x[j][0];
      const double dely = yi - x[j][1];
      const double delz = zi - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const double radj = radius[j];
      const double radsum = radi + radj;
      double *history = &allhistory[3 * jj];

      if (rsq >= radsum * radsum) {
        // most candidates never touch: leave their zeroed history lines untouched
        if (touch[jj]) {
          touch[jj] = 0;
          history[0] = history[1] = history[2] = 0.0;
        }
        continue;
      }
      touch[jj] = 1;
      // the contact normal is undefined: stop rather than spread NaN
      if (__builtin_expect(rsq == 0.0, 0)) same_position_error(i, j);

      // declared per contact so that the compiler drops the outputs not used here
      gc::ContactInput in;
      gc::ContactOutput out;
      fill_contact_input(in, i, j, delx, dely, delz, rsq, radi, radj,
                         effective_mass(i, j, rmass, mask, freeze_bit, mrigid), v, omega);
      gc::hertz_sjkr_contact(pc[itype * stride + type[j]], in, history, dt_local, UPDATE_HISTORY,
                             TANGENTIAL_REDUCE, STRICT, out);

      // special bonds between spheres are rare: scale only when they apply
      if (SPECIAL && factor_lj != 1.0)
        for (int k = 0; k < 3; k++) {
          out.f[k] *= factor_lj;
          out.torque_i[k] *= factor_lj;
          out.torque_j[k] *= factor_lj;
        }
      const double fx = out.f[0];
      const double fy = out.f[1];
      const double fz = out.f[2];
      f[i][0] += fx;
      f[i][1] += fy;
      f[i][2] += fz;
      torque[i][0] += out.torque_i[0];
      torque[i][1] += out.torque_i[1];
      torque[i][2] += out.torque_i[2];

      if (newton_pair || j < nlocal) {
        f[j][0] -= fx;
        f[j][1] -= fy;
        f[j][2] -= fz;
        torque[j][0] += out.torque_j[0];
        torque[j][1] += out.torque_j[1];
        torque[j][2] += out.torque_j[2];
      }

      if (evflag) tally(i, j, nlocal, newton_pair, fx, fy, fz, delx, dely, delz);
    }
  }
}

}    // namespace LAMMPS_NS

#endif
