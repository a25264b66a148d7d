// Helpers for integration tests: a LAMMPS instance made through its C++ API
// with the granlube plugin loaded, fed commands line by line.
#ifndef GRANLUBE_TEST_LAMMPS_FIXTURE_H
#define GRANLUBE_TEST_LAMMPS_FIXTURE_H

#include "atom.h"
#include "compute.h"
#include "domain.h"
#include "modify.h"
#include "exceptions.h"
#include "input.h"
#include "lammps.h"
#include "variable.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace granlube_test {

inline std::string plugin_path() { return GRANLUBE_PLUGIN; }

// an empty 2-type box for atom style sphere, 4 x 4 x 4 around the origin
const std::string kSphereBox = R"(
units lj
atom_style sphere
comm_modify vel yes
region box block -2 2 -2 2 -2 2
create_box 2 box
)";
inline std::string potentials_dir() { return GRANLUBE_POTENTIALS; }

class Lammps {
 public:
  explicit Lammps(MPI_Comm comm = MPI_COMM_WORLD, const std::string &logfile = "none")
  {
    std::vector<std::string> args = {"granlube_test", "-log", logfile, "-echo", "none",
                                     "-screen", "none", "-nocite"};
    std::vector<char *> argv;
    for (auto &a : args) argv.push_back(a.data());
    storage_ = args;
    lmp_ = std::make_unique<LAMMPS_NS::LAMMPS>((int) argv.size(), argv.data(), comm);
    cmd("plugin load " + plugin_path());
  }

  void cmd(const std::string &line) { lmp_->input->one(line); }

  void cmds(const std::string &block)
  {
    std::istringstream in(block);
    std::string line;
    while (std::getline(in, line))
      if (line.find_first_not_of(" \t") != std::string::npos) cmd(line);
  }

  // value of an equal-style expression, e.g. "x[2]" or "c_ke"
  double eval(const std::string &expr)
  {
    std::string name = "granlube_test_eval";
    cmd("variable " + name + " equal " + expr);
    auto *var = lmp_->input->variable;
    return var->compute_equal(var->find(name.c_str()));
  }

  // per-atom quantity gathered by atom ID on every rank: "x" with column k, etc.
  std::map<long, std::vector<double>> gather(const std::string &what)
  {
    auto *atom = lmp_->atom;
    const int nlocal = atom->nlocal;
    std::vector<double> local;
    for (int i = 0; i < nlocal; ++i) {
      local.push_back((double) atom->tag[i]);
      const double *row = nullptr;
      double unwrapped[3];
      if (what == "xu") {
        lmp_->domain->unmap(atom->x[i], atom->image[i], unwrapped);
        row = unwrapped;
      } else if (what == "x") row = atom->x[i];
      else if (what == "v") row = atom->v[i];
      else if (what == "f") row = atom->f[i];
      else if (what == "omega") row = atom->omega[i];
      else if (what == "torque") row = atom->torque[i];
      for (int k = 0; k < 3; ++k) local.push_back(row[k]);
    }
    return allgather(local, 4);
  }

  std::map<long, std::vector<double>> allgather(const std::vector<double> &local, int width)
  {
    MPI_Comm comm = lmp_->world;
    int nprocs;
    MPI_Comm_size(comm, &nprocs);
    int n = (int) local.size();
    std::vector<int> counts(nprocs), displs(nprocs);
    MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
    int total = 0;
    for (int p = 0; p < nprocs; ++p) {
      displs[p] = total;
      total += counts[p];
    }
    std::vector<double> all(total);
    MPI_Allgatherv(local.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(),
                   MPI_DOUBLE, comm);
    std::map<long, std::vector<double>> out;
    for (int k = 0; k < total; k += width)
      out[(long) all[k]] = std::vector<double>(all.begin() + k + 1, all.begin() + k + width);
    return out;
  }

  // per-atom vector (col < 0) or array column of a compute, by atom ID, all ranks
  std::map<long, double> peratom(const std::string &id, int col = -1)
  {
    auto *c = lmp_->modify->get_compute_by_id(id);
    c->compute_peratom();
    std::vector<double> local;
    for (int i = 0; i < lmp_->atom->nlocal; ++i) {
      local.push_back((double) lmp_->atom->tag[i]);
      local.push_back(col < 0 ? c->vector_atom[i] : c->array_atom[i][col]);
    }
    std::map<long, double> out;
    for (const auto &[tag, v] : allgather(local, 2)) out[tag] = v[0];
    return out;
  }

  // global array of a compute (already summed over ranks by the compute)
  double **global_array(const std::string &id)
  {
    auto *c = lmp_->modify->get_compute_by_id(id);
    c->compute_array();
    return c->array;
  }

  double global_scalar(const std::string &id)
  {
    return lmp_->modify->get_compute_by_id(id)->compute_scalar();
  }

  LAMMPS_NS::LAMMPS *get() { return lmp_.get(); }

 private:
  std::vector<std::string> storage_;
  std::unique_ptr<LAMMPS_NS::LAMMPS> lmp_;
};

// Runs the commands in a fresh instance and returns the error text, or "" if none.
inline std::string error_of(const std::string &block, MPI_Comm comm = MPI_COMM_WORLD)
{
  try {
    Lammps lmp(comm);
    lmp.cmds(block);
  } catch (LAMMPS_NS::LAMMPSAbortException &e) {
    return e.what();
  } catch (LAMMPS_NS::LAMMPSException &e) {
    return e.what();
  }
  return "";
}

#define EXPECT_LAMMPS_ERROR(block, pattern)                                              \
  do {                                                                                   \
    const std::string granlube_err = granlube_test::error_of(block);                     \
    EXPECT_TRUE(std::regex_search(granlube_err, std::regex(pattern)))                    \
        << "expected error matching '" << (pattern) << "', got '" << granlube_err << "'"; \
  } while (0)

inline bool is_rank0()
{
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  return me == 0;
}

// a fresh directory made by rank 0, its name known to all ranks
inline std::string shared_tempdir()
{
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  char name[64] = "/tmp/granlube_test_XXXXXX";
  if (me == 0 && !mkdtemp(name)) name[0] = 0;
  MPI_Bcast(name, sizeof(name), MPI_CHAR, 0, MPI_COMM_WORLD);
  return name;
}

// Runs the commands in a fresh instance that logs to a fresh directory and
// returns the log text on rank 0 (which writes it; "" on the other ranks).
// Collective: every rank must call it.
inline std::string log_of_run(const std::string &commands)
{
  const std::string dir = shared_tempdir();
  const std::string name = dir + "/log.lammps";
  {
    Lammps lmp(MPI_COMM_WORLD, name);
    lmp.cmds(commands);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  if (!is_rank0()) return "";
  std::ifstream in(name);
  std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::system(("rm -rf " + dir).c_str());
  return log;
}

inline double max_abs_diff(const std::map<long, std::vector<double>> &a,
                           const std::map<long, std::vector<double>> &b)
{
  double m = 0.0;
  EXPECT_EQ(a.size(), b.size());
  for (const auto &[id, va] : a) {
    auto it = b.find(id);
    if (it == b.end()) return INFINITY;
    for (size_t k = 0; k < va.size(); ++k) m = std::max(m, std::fabs(va[k] - it->second[k]));
  }
  return m;
}

}    // namespace granlube_test

#endif
