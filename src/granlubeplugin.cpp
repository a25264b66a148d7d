/* granlube: registers the plugin's styles with LAMMPS (plugin load). */

#include "lammpsplugin.h"

#include "version.h"

#include "compute_contact_types.h"
#include "compute_contact_types_atom.h"
#include "compute_coverage_atom.h"
#include "fix_neigh_history_hertz_sjkr.h"
#include "pair_hertz_sjkr.h"
#ifdef GRANLUBE_OPENMP
#include "pair_hertz_sjkr_omp.h"
#endif

using namespace LAMMPS_NS;

static Pair *hertz_sjkr_creator(LAMMPS *lmp)
{
  return new PairHertzSJKR(lmp);
}

#ifdef GRANLUBE_OPENMP
static Pair *hertz_sjkr_omp_creator(LAMMPS *lmp)
{
  return new PairHertzSJKROMP(lmp);
}
#endif

static Compute *coverage_atom_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new ComputeCoverageAtom(lmp, narg, arg);
}

static Compute *contact_types_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new ComputeContactTypes(lmp, narg, arg);
}

static Compute *contact_types_atom_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new ComputeContactTypesAtom(lmp, narg, arg);
}

static Fix *history_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new FixNeighHistoryHertzSJKR(lmp, narg, arg);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto register_plugin = (lammpsplugin_regfunc) regfunc;
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.author = "granlube developers";
  plugin.handle = handle;

  plugin.style = "pair";
  plugin.name = "hertz/sjkr";
  plugin.info = "granlube: Hertz + restitution damping + history friction + SJKR cohesion";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &hertz_sjkr_creator;
  (*register_plugin)(&plugin, lmp);

#ifdef GRANLUBE_OPENMP
  plugin.name = "hertz/sjkr/omp";
  plugin.info = "granlube: hertz/sjkr with OpenMP threads";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &hertz_sjkr_omp_creator;
  (*register_plugin)(&plugin, lmp);
#endif

  plugin.style = "compute";
  plugin.name = "coverage/atom";
  plugin.info = "granlube: surface coverage of spheres by contacting spheres of a group";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &coverage_atom_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "contact/types";
  plugin.info = "granlube: contact counts per type pair and their total";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &contact_types_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "contact/types/atom";
  plugin.info = "granlube: per-atom contact counts by partner type and coordination number";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &contact_types_atom_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "NEIGH_HISTORY/HERTZ_SJKR";
  plugin.info = "granlube: contact history store of pair hertz/sjkr (internal)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &history_creator;
  (*register_plugin)(&plugin, lmp);
}
