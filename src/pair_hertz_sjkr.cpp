/* ----------------------------------------------------------------------
   granlube: pair style hertz/sjkr (see doc/pair_hertz_sjkr.rst)

   The LAMMPS plumbing (neighbor lists, contact history, frozen and rigid
   partners, restart, data files) around the contact kernel in
   contact_hertz_sjkr.h, which holds every formula.
------------------------------------------------------------------------- */

#include "pair_hertz_sjkr.h"
#include "pair_hertz_sjkr_eval.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "fix_dummy.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "potential_file_reader.h"
#include "tokenizer.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;
namespace gc = granlube::contact;

static constexpr int NCOEFF = 5;    // kn kt e mu cohesion
static const char *const HISTORY_ID = "NEIGH_HISTORY_HERTZ_SJKR";

/* ---------------------------------------------------------------------- */

PairHertzSJKR::PairHertzSJKR(LAMMPS *lmp) : Pair(lmp)
{
  single_enable = 1;
  no_virial_fdotr_compute = 1;
  centroidstressflag = CENTROID_NOTAVAIL;
  finitecutflag = 1;
  restartinfo = 1;
  writedata = 1;
  nondefault_history_transfer = 0;    // tangential displacement is antisymmetric

  // ft(3) |ft| vn(3) vt(3) f_coh delta
  single_extra = 12;
  svector = new double[single_extra];

  tangential_reduce = 0;
  dt_check_fraction = 0.2;
  vmax = 1.0;

  kn = kt = restitution = mu = cohesion = nullptr;
  coeff_set = nullptr;
  constants = nullptr;
  atom_ntypes = 0;
  onerad_dynamic = onerad_frozen = maxrad_dynamic = maxrad_frozen = nullptr;

  dt = update->dt;
  freeze_group_bit = 0;
  neighprev = 0;
  nmax = 0;
  mass_rigid = nullptr;
  fix_rigid = nullptr;
  comm_forward = 1;

  // A fixed history fix ID (no instance number) so that read_restart in a fresh
  // session finds the contact history written by a session that redefined the
  // pair style; only a second live instance (pair hybrid) gets a numbered ID.
  history_id = HISTORY_ID;
  if (modify->get_fix_by_id(history_id) || modify->get_fix_by_id(history_id + "_DUMMY"))
    history_id += std::to_string(instance_me);

  // placeholder that keeps the history fix at the position of the pair style
  fix_history = nullptr;
  fix_dummy =
      dynamic_cast<FixDummy *>(modify->add_fix(history_id + "_DUMMY all DUMMY"));
}

/* ---------------------------------------------------------------------- */

PairHertzSJKR::~PairHertzSJKR()
{
  if (copymode) return;
  delete[] svector;

  if (!fix_history)
    modify->delete_fix(history_id + "_DUMMY");
  else
    modify->delete_fix(history_id);

  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(kn);
    memory->destroy(kt);
    memory->destroy(restitution);
    memory->destroy(mu);
    memory->destroy(cohesion);
    memory->destroy(coeff_set);
    delete[] constants;
    delete[] onerad_dynamic;
    delete[] onerad_frozen;
    delete[] maxrad_dynamic;
    delete[] maxrad_frozen;
  }
  memory->destroy(mass_rigid);
}

/* ---------------------------------------------------------------------- */

void PairHertzSJKR::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  const bool update_history = (update->setupflag == 0);

  refresh_rigid_masses();

  eval(0, list->inum, atom->f, atom->torque, update_history,
       [this](int i, int j, int nlocal, int newton_pair, double fx, double fy, double fz,
              double delx, double dely, double delz) {
         ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, fx, fy, fz, delx, dely, delz);
       });
}

/* ----------------------------------------------------------------------
   rigid-body masses for owned and ghost atoms, refreshed on reneighboring
------------------------------------------------------------------------- */

void PairHertzSJKR::refresh_rigid_masses()
{
  if (!fix_rigid || neighbor->ago != 0) return;
  int tmp;
  int *body = (int *) fix_rigid->extract("body", tmp);
  auto *mass_body = (double *) fix_rigid->extract("masstotal", tmp);
  if (atom->nmax > nmax) {
    memory->destroy(mass_rigid);
    nmax = atom->nmax;
    memory->create(mass_rigid, nmax, "pair:mass_rigid");
  }
  for (int i = 0; i < atom->nlocal; i++) mass_rigid[i] = (body[i] >= 0) ? mass_body[body[i]] : 0.0;
  comm->forward_comm(this);
}

/* ---------------------------------------------------------------------- */

void PairHertzSJKR::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  atom_ntypes = n;

  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  memory->create(coeff_set, n + 1, n + 1, "pair:coeff_set");
  for (int i = 0; i <= n; i++)
    for (int j = 0; j <= n; j++) setflag[i][j] = coeff_set[i][j] = 0;
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  memory->create(kn, n + 1, n + 1, "pair:kn");
  memory->create(kt, n + 1, n + 1, "pair:kt");
  memory->create(restitution, n + 1, n + 1, "pair:e");
  memory->create(mu, n + 1, n + 1, "pair:mu");
  memory->create(cohesion, n + 1, n + 1, "pair:cohesion");
  for (int i = 0; i <= n; i++)
    for (int j = 0; j <= n; j++)
      kn[i][j] = kt[i][j] = restitution[i][j] = mu[i][j] = cohesion[i][j] = 0.0;
  constants = new gc::PairConstants[(n + 1) * (n + 1)];

  onerad_dynamic = new double[n + 1];
  onerad_frozen = new double[n + 1];
  maxrad_dynamic = new double[n + 1];
  maxrad_frozen = new double[n + 1];
}

/* ----------------------------------------------------------------------
   pair_style hertz/sjkr [tangential_reduce no|yes] [dt_check FRACTION|no] [vmax V]
------------------------------------------------------------------------- */

void PairHertzSJKR::settings(int narg, char **arg)
{
  tangential_reduce = 0;
  dt_check_fraction = 0.2;
  vmax = 1.0;

  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "tangential_reduce") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style hertz/sjkr tangential_reduce", error);
      tangential_reduce = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "dt_check") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style hertz/sjkr dt_check", error);
      if (strcmp(arg[iarg + 1], "no") == 0) {
        dt_check_fraction = 0.0;
      } else {
        dt_check_fraction = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
        if (dt_check_fraction <= 0.0)
          error->all(FLERR, "Pair style hertz/sjkr dt_check fraction must be > 0 or 'no', got {}",
                     arg[iarg + 1]);
      }
      iarg += 2;
    } else if (strcmp(arg[iarg], "vmax") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style hertz/sjkr vmax", error);
      vmax = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (vmax <= 0.0)
        error->all(FLERR, "Pair style hertz/sjkr vmax must be > 0, got {}", arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, "Unknown pair_style hertz/sjkr keyword: {}", arg[iarg]);
    }
  }
}

/* ---------------------------------------------------------------------- */

void PairHertzSJKR::check_values(const std::string &where, double kn_, double kt_, double e_,
                                 double mu_, double c_)
{
  if (kn_ < 0.0) error->all(FLERR, "{}: kn must be >= 0, got {}", where, kn_);
  if (kt_ < 0.0) error->all(FLERR, "{}: kt must be >= 0, got {}", where, kt_);
  if (e_ <= 0.0 || e_ > 1.0) error->all(FLERR, "{}: e must be in (0,1], got {}", where, e_);
  if (mu_ < 0.0) error->all(FLERR, "{}: mu must be >= 0, got {}", where, mu_);
  if (c_ < 0.0) error->all(FLERR, "{}: cohesion must be >= 0, got {}", where, c_);
}

void PairHertzSJKR::set_pair(int i, int j, double kn_, double kt_, double e_, double mu_,
                             double c_)
{
  kn[i][j] = kn[j][i] = kn_;
  kt[i][j] = kt[j][i] = kt_;
  restitution[i][j] = restitution[j][i] = e_;
  mu[i][j] = mu[j][i] = mu_;
  cohesion[i][j] = cohesion[j][i] = c_;
  coeff_set[i][j] = coeff_set[j][i] = 1;
  setflag[i][j] = 1;
}

/* ----------------------------------------------------------------------
   pair_coeff I J kn KN kt KT e E mu MU [cohesion C]
   pair_coeff I J E_mod Y nu NU e E mu MU [cohesion C]
   pair_coeff * * FILE name_1 ... name_ntypes
------------------------------------------------------------------------- */

void PairHertzSJKR::coeff(int narg, char **arg)
{
  if (narg < 3) utils::missing_cmd_args(FLERR, "pair_coeff hertz/sjkr", error);
  if (!allocated) allocate();

  if (strcmp(arg[2], "kn") != 0 && strcmp(arg[2], "E_mod") != 0) {
    if (strcmp(arg[0], "*") != 0 || strcmp(arg[1], "*") != 0)
      error->all(FLERR,
                 "Unknown pair_coeff hertz/sjkr keyword: {} (expected kn or E_mod, or "
                 "'pair_coeff * * FILE species...')",
                 arg[2]);
    read_file(arg[2], narg - 3, &arg[3]);
  } else {
    int ilo, ihi, jlo, jhi;
    utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
    utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

    double kn_ = -1.0, kt_ = -1.0, ymod = -1.0, nu_ = 2.0, e_ = -1.0, mu_ = -1.0, c_ = 0.0;
    bool has_kn = false, has_kt = false, has_y = false, has_nu = false, has_e = false,
         has_mu = false;
    for (int iarg = 2; iarg < narg; iarg += 2) {
      const std::string key = arg[iarg];
      if (key != "kn" && key != "kt" && key != "E_mod" && key != "nu" && key != "e" &&
          key != "mu" && key != "cohesion")
        error->all(FLERR, "Unknown pair_coeff hertz/sjkr keyword: {}", key);
      if (iarg + 1 >= narg)
        error->all(FLERR, "Missing value for pair_coeff hertz/sjkr keyword {}", key);
      const double value = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (key == "kn") { kn_ = value; has_kn = true; }
      else if (key == "kt") { kt_ = value; has_kt = true; }
      else if (key == "E_mod") { ymod = value; has_y = true; }
      else if (key == "nu") { nu_ = value; has_nu = true; }
      else if (key == "e") { e_ = value; has_e = true; }
      else if (key == "mu") { mu_ = value; has_mu = true; }
      else c_ = value;
    }
    if ((has_kn || has_kt) && (has_y || has_nu))
      error->all(FLERR, "pair_coeff hertz/sjkr: use either kn/kt or E_mod/nu, not both");
    if (has_y || has_nu) {
      if (!has_y || !has_nu)
        error->all(FLERR, "pair_coeff hertz/sjkr: keyword {} is required", has_y ? "nu" : "E_mod");
      if (ymod < 0.0) error->all(FLERR, "pair_coeff hertz/sjkr: E_mod must be >= 0, got {}", ymod);
      if (nu_ <= -1.0 || nu_ > 0.5)
        error->all(FLERR, "pair_coeff hertz/sjkr: nu must be in (-1,0.5], got {}", nu_);
      kn_ = gc::kn_from_material(ymod, nu_);
      kt_ = gc::kt_from_material(ymod, nu_);
    } else {
      if (!has_kn) error->all(FLERR, "pair_coeff hertz/sjkr: keyword kn is required");
      if (!has_kt) error->all(FLERR, "pair_coeff hertz/sjkr: keyword kt is required");
    }
    if (!has_e) error->all(FLERR, "pair_coeff hertz/sjkr: keyword e is required");
    if (!has_mu) error->all(FLERR, "pair_coeff hertz/sjkr: keyword mu is required");
    check_values("pair_coeff hertz/sjkr", kn_, kt_, e_, mu_, c_);

    int count = 0;
    for (int i = ilo; i <= ihi; i++)
      for (int j = MAX(jlo, i); j <= jhi; j++) {
        set_pair(i, j, kn_, kt_, e_, mu_, c_);
        count++;
      }
    if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients");
  }

  // Pair::init() refuses an unset I,I pair with a generic message before the
  // style is asked; init_one() names the missing pair instead.
  for (int i = 1; i <= atom->ntypes; i++) setflag[i][i] = 1;
}

/* ----------------------------------------------------------------------
   table file: one line per species pair "name_i name_j kn kt e mu C"
------------------------------------------------------------------------- */

void PairHertzSJKR::read_file(const char *file, int nnames, char **names)
{
  const int n = atom->ntypes;
  if (nnames != n)
    error->all(FLERR,
               "pair_coeff * * {} needs one species name (or NULL) per atom type: {} given for {} "
               "types",
               file, nnames, n);

  // values[I][J] of mapped pairs, filled on rank 0, broadcast
  std::vector<double> values((size_t) (n + 1) * (n + 1) * NCOEFF, 0.0);
  std::vector<int> found((size_t) (n + 1) * (n + 1), 0);

  // rank 0 reads; a problem is reported by all ranks together, never by one alone
  std::string message;
  if (comm->me == 0) {
    struct Entry {
      std::string a, b;
      double v[NCOEFF];
    };
    std::vector<Entry> entries;
    try {
      PotentialFileReader reader(lmp, file, "hertz/sjkr");
      char *line;
      int lineno = 0;
      while ((line = reader.next_line(2 + NCOEFF))) {
        ++lineno;
        ValueTokenizer words(line);
        if (words.count() != 2 + NCOEFF)
          throw TokenizerException(fmt::format("entry {} has {} words, expected {}", lineno,
                                               words.count(), 2 + NCOEFF),
                                   utils::trim(line));
        Entry e;
        e.a = words.next_string();
        e.b = words.next_string();
        for (double &x : e.v) x = words.next_double();
        entries.push_back(e);
      }
    } catch (std::exception &e) {
      message = fmt::format("Error reading hertz/sjkr file {}: {}", file, e.what());
    }

    for (int i = 1; i <= n; i++) {
      if (strcmp(names[i - 1], "NULL") == 0) continue;
      for (int j = i; j <= n; j++) {
        if (strcmp(names[j - 1], "NULL") == 0) continue;
        const Entry *hit = nullptr;
        for (const auto &e : entries)
          if ((e.a == names[i - 1] && e.b == names[j - 1]) ||
              (e.a == names[j - 1] && e.b == names[i - 1]))
            hit = &e;
        if (!hit && message.empty())
          message = fmt::format("hertz/sjkr file {} has no entry for species pair {} {} (types {} {})",
                                file, names[i - 1], names[j - 1], i, j);
        if (!hit) continue;
        found[i * (n + 1) + j] = 1;
        for (int k = 0; k < NCOEFF; k++) values[(i * (n + 1) + j) * NCOEFF + k] = hit->v[k];
      }
    }
  }

  int len = (int) message.size();
  MPI_Bcast(&len, 1, MPI_INT, 0, world);
  if (len > 0) {
    message.resize(len);
    MPI_Bcast(&message[0], len, MPI_CHAR, 0, world);
    error->all(FLERR, message);
  }
  MPI_Bcast(values.data(), (int) values.size(), MPI_DOUBLE, 0, world);
  MPI_Bcast(found.data(), (int) found.size(), MPI_INT, 0, world);
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++)
      if (found[i * (n + 1) + j]) {
        const double *v = &values[(i * (n + 1) + j) * NCOEFF];
        check_values(fmt::format("hertz/sjkr file {} types {} {} ({} {})", file, i, j, names[i - 1],
                                 names[j - 1]),
                     v[0], v[1], v[2], v[3], v[4]);
        set_pair(i, j, v[0], v[1], v[2], v[3], v[4]);
      }
}

/* ---------------------------------------------------------------------- */

void PairHertzSJKR::init_style()
{
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Pair style hertz/sjkr requires atom style sphere (radius, rmass, omega, "
                      "torque)");
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "Pair style hertz/sjkr requires ghost atoms store velocity: use "
                      "'comm_modify vel yes'");

  neighbor->add_request(this, NeighConst::REQ_SIZE | NeighConst::REQ_HISTORY);
  dt = update->dt;

  if (fix_history == nullptr) {
    auto cmd = fmt::format("{} all NEIGH_HISTORY/HERTZ_SJKR 3", history_id);
    fix_history = dynamic_cast<FixNeighHistory *>(
        modify->replace_fix(history_id + "_DUMMY", cmd, 1));
    fix_history->pair = this;
  }

  auto freezes = modify->get_fix_by_style("^freeze");
  if (freezes.size() > 1) error->all(FLERR, "Pair style hertz/sjkr allows only one fix freeze");
  freeze_group_bit = freezes.empty() ? 0 : freezes.front()->groupbit;

  fix_rigid = nullptr;
  for (const auto &ifix : modify->get_fix_list())
    if (ifix->rigid_flag) {
      if (fix_rigid) error->all(FLERR, "Pair style hertz/sjkr allows only one fix rigid");
      fix_rigid = ifix;
    }

  // per-type maximum radii, including particles fix pour/deposit will insert
  const int n = atom->ntypes;
  auto pours = modify->get_fix_by_style("^pour");
  auto deps = modify->get_fix_by_style("^deposit");
  for (int i = 1; i <= n; i++) {
    onerad_dynamic[i] = onerad_frozen[i] = 0.0;
    for (auto &ifix : pours) {
      int itype = i;
      double maxrad = *((double *) ifix->extract("radius", itype));
      if (maxrad > 0.0) onerad_dynamic[i] = maxrad;
    }
    for (auto &ifix : deps) {
      int itype = i;
      double maxrad = *((double *) ifix->extract("radius", itype));
      if (maxrad > 0.0) onerad_dynamic[i] = maxrad;
    }
  }
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  const int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) {
    double &slot = (mask[i] & freeze_group_bit) ? onerad_frozen[type[i]] : onerad_dynamic[type[i]];
    slot = MAX(slot, radius[i]);
  }
  MPI_Allreduce(&onerad_dynamic[1], &maxrad_dynamic[1], n, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(&onerad_frozen[1], &maxrad_frozen[1], n, MPI_DOUBLE, MPI_MAX, world);

  fix_history = dynamic_cast<FixNeighHistory *>(modify->get_fix_by_id(history_id));
  if (!fix_history) error->all(FLERR, "Could not find pair hertz/sjkr fix neigh history ID");

  if (dt_check_fraction > 0.0) check_timestep();
}

/* ----------------------------------------------------------------------
   warn when dt > fraction * Hertz contact time for any type pair present,
   using the smallest particle of each type (the shortest contact time)
------------------------------------------------------------------------- */

void PairHertzSJKR::check_timestep()
{
  const int n = atom->ntypes;
  std::vector<double> rmin(n + 1, INFINITY), mmin(n + 1, INFINITY);
  std::vector<double> rall(n + 1), mall(n + 1);
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = atom->type[i];
    if (atom->radius[i] < rmin[t]) {
      rmin[t] = atom->radius[i];
      mmin[t] = atom->rmass[i];
    }
  }
  MPI_Allreduce(rmin.data(), rall.data(), n + 1, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(mmin.data(), mall.data(), n + 1, MPI_DOUBLE, MPI_MIN, world);
  if (comm->me != 0) return;

  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) {
      if (!coeff_set[i][j] || kn[i][j] <= 0.0) continue;
      if (!std::isfinite(rall[i]) || !std::isfinite(rall[j])) continue;
      if (rall[i] <= 0.0 || rall[j] <= 0.0) continue;
      const double reff = gc::effective_radius(rall[i], rall[j]);
      const double meff = gc::effective_mass(mall[i], mall[j]);
      const double t_hertz = gc::hertz_contact_time(meff, reff, kn[i][j], vmax);
      if (dt > dt_check_fraction * t_hertz)
        error->warning(FLERR,
                       "Pair style hertz/sjkr: timestep {:.6g} exceeds {} x Hertz contact time "
                       "{:.6g} of type pair {} {} (vmax {})",
                       dt, dt_check_fraction, t_hertz, i, j, vmax);
    }
}

/* ---------------------------------------------------------------------- */

double PairHertzSJKR::init_one(int i, int j)
{
  if (!coeff_set[i][j])
    error->all(FLERR,
               "Pair style hertz/sjkr: coefficients for type pair {} {} are not set (no mixing: "
               "every pair that can meet needs a pair_coeff line or a file entry)",
               i, j);

  const auto c = gc::make_pair_constants(kn[i][j], kt[i][j], restitution[i][j], mu[i][j],
                                         cohesion[i][j]);
  constants[pair_slot(i, j)] = c;
  constants[pair_slot(j, i)] = c;

  // contact range: dynamic-dynamic and dynamic-frozen, not frozen-frozen
  double cutoff = maxrad_dynamic[i] + maxrad_dynamic[j];
  cutoff = MAX(cutoff, maxrad_frozen[i] + maxrad_dynamic[j]);
  cutoff = MAX(cutoff, maxrad_dynamic[i] + maxrad_frozen[j]);
  return cutoff;
}

/* ---------------------------------------------------------------------- */

void PairHertzSJKR::write_restart_settings(FILE *fp)
{
  fwrite(&tangential_reduce, sizeof(int), 1, fp);
  fwrite(&dt_check_fraction, sizeof(double), 1, fp);
  fwrite(&vmax, sizeof(double), 1, fp);
}

void PairHertzSJKR::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) {
    utils::sfread(FLERR, &tangential_reduce, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &dt_check_fraction, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &vmax, sizeof(double), 1, fp, nullptr, error);
  }
  MPI_Bcast(&tangential_reduce, 1, MPI_INT, 0, world);
  MPI_Bcast(&dt_check_fraction, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&vmax, 1, MPI_DOUBLE, 0, world);
}

void PairHertzSJKR::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&coeff_set[i][j], sizeof(int), 1, fp);
      if (coeff_set[i][j]) {
        const double v[NCOEFF] = {kn[i][j], kt[i][j], restitution[i][j], mu[i][j],
                                  cohesion[i][j]};
        fwrite(v, sizeof(double), NCOEFF, fp);
      }
    }
}

void PairHertzSJKR::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      int set = 0;
      if (me == 0) utils::sfread(FLERR, &set, sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&set, 1, MPI_INT, 0, world);
      if (!set) continue;
      double v[NCOEFF];
      if (me == 0) utils::sfread(FLERR, v, sizeof(double), NCOEFF, fp, nullptr, error);
      MPI_Bcast(v, NCOEFF, MPI_DOUBLE, 0, world);
      set_pair(i, j, v[0], v[1], v[2], v[3], v[4]);
    }
  for (int i = 1; i <= atom->ntypes; i++) setflag[i][i] = 1;
}

/* ---------------------------------------------------------------------- */

void PairHertzSJKR::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    if (coeff_set[i][i])
      fmt::print(fp, "{} kn {:.16g} kt {:.16g} e {:.16g} mu {:.16g} cohesion {:.16g}\n", i,
                 kn[i][i], kt[i][i], restitution[i][i], mu[i][i], cohesion[i][i]);
}

void PairHertzSJKR::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (coeff_set[i][j])
        fmt::print(fp, "{} {} kn {:.16g} kt {:.16g} e {:.16g} mu {:.16g} cohesion {:.16g}\n", i,
                   j, kn[i][j], kt[i][j], restitution[i][j], mu[i][j], cohesion[i][j]);
}

/* ---------------------------------------------------------------------- */

void PairHertzSJKR::reset_dt()
{
  dt = update->dt;
}

/* ----------------------------------------------------------------------
   one contact for compute pair/local: fforce*del is the normal force on i;
   svector = ft(3), |ft|, vn(3), vt(3), f_coh, delta. History is not advanced.
------------------------------------------------------------------------- */

double PairHertzSJKR::single(int i, int j, int itype, int jtype, double rsq, double /*factor_coul*/,
                             double factor_lj, double &fforce)
{
  const double radi = atom->radius[i];
  const double radj = atom->radius[j];
  if (rsq >= (radi + radj) * (radi + radj)) {
    fforce = 0.0;
    for (int m = 0; m < single_extra; m++) svector[m] = 0.0;
    return 0.0;
  }

  // find the history slot of j among i's neighbors, starting after the last hit
  const int jnum = list->numneigh[i];
  const int *jlist = list->firstneigh[i];
  double *allhistory = fix_history->firstvalue[i];
  for (int jj = 0; jj < jnum; jj++) {
    neighprev++;
    if (neighprev >= jnum) neighprev = 0;
    if ((jlist[neighprev] & NEIGHMASK) == j) break;
  }
  double history[3] = {allhistory[3 * neighprev], allhistory[3 * neighprev + 1],
                       allhistory[3 * neighprev + 2]};

  double **x = atom->x;
  double **v = atom->v;
  double **omega = atom->omega;
  gc::ContactInput in;
  for (int k = 0; k < 3; k++) {
    in.dx[k] = x[i][k] - x[j][k];
    in.vr[k] = v[i][k] - v[j][k];
    in.wi[k] = omega[i][k];
    in.wj[k] = omega[j][k];
  }
  in.rsq = rsq;
  in.ri = radi;
  in.rj = radj;
  in.meff = effective_mass(i, j, atom->rmass, atom->mask, freeze_group_bit,
                           fix_rigid ? mass_rigid : nullptr);
  gc::ContactOutput out;
  gc::hertz_sjkr_contact(pair_constants(itype, jtype), in, history, dt, false, tangential_reduce,
                         out);

  const double r = sqrt(rsq);
  fforce = factor_lj * out.fn_total / r;
  const double ftmag = sqrt(out.ft[0] * out.ft[0] + out.ft[1] * out.ft[1] + out.ft[2] * out.ft[2]);
  for (int k = 0; k < 3; k++) {
    svector[k] = factor_lj * out.ft[k];
    svector[4 + k] = out.vn * in.dx[k] / r;
    svector[7 + k] = out.vt[k];
  }
  svector[3] = factor_lj * ftmag;
  svector[10] = out.f_coh;
  svector[11] = out.delta;
  return 0.0;
}

/* ---------------------------------------------------------------------- */

int PairHertzSJKR::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/,
                                     int * /*pbc*/)
{
  for (int i = 0; i < n; i++) buf[i] = mass_rigid[list[i]];
  return n;
}

void PairHertzSJKR::unpack_forward_comm(int n, int first, double *buf)
{
  for (int i = 0; i < n; i++) mass_rigid[first + i] = buf[i];
}

/* ---------------------------------------------------------------------- */

void *PairHertzSJKR::extract(const char *str, int &dim)
{
  dim = 2;
  if (strcmp(str, "kn") == 0) return (void *) kn;
  if (strcmp(str, "kt") == 0) return (void *) kt;
  if (strcmp(str, "e") == 0) return (void *) restitution;
  if (strcmp(str, "mu") == 0) return (void *) mu;
  if (strcmp(str, "cohesion") == 0) return (void *) cohesion;
  return nullptr;
}

double PairHertzSJKR::memory_usage()
{
  return (double) nmax * sizeof(double);
}

double PairHertzSJKR::atom2cut(int i)
{
  return 2.0 * atom->radius[i];
}

double PairHertzSJKR::radii2cut(double r1, double r2)
{
  return r1 + r2;
}
