// Bad input to pair hertz/sjkr: every case is a clear LAMMPS error, not a crash.
#include "lammps_fixture.h"

#include <cstdio>

namespace {

const std::string kBox = R"(
units lj
atom_style sphere
comm_modify vel yes
region box block -2 2 -2 2 -2 2
create_box 2 box
create_atoms 1 single 0 0 0
create_atoms 2 single 1 0 0
set type 2 diameter 0.1
)";

std::string with_coeffs(const std::string &line11)
{
  return kBox + "pair_style hertz/sjkr\n" + line11 + "\n";
}

const std::string kGood = "kn 2e6 kt 2e6 e 0.7 mu 0.3";

}    // namespace

TEST(PairErrors, RestitutionOutOfRange)
{
  EXPECT_LAMMPS_ERROR(with_coeffs("pair_coeff 1 1 kn 2e6 kt 2e6 e 0 mu 0.3"), "e must be in \\(0,1\\], got 0");
  EXPECT_LAMMPS_ERROR(with_coeffs("pair_coeff 1 1 kn 2e6 kt 2e6 e -0.5 mu 0.3"), "e must be in \\(0,1\\]");
  EXPECT_LAMMPS_ERROR(with_coeffs("pair_coeff 1 1 kn 2e6 kt 2e6 e 1.2 mu 0.3"), "e must be in \\(0,1\\], got 1.2");
}

TEST(PairErrors, NegativeCoefficients)
{
  EXPECT_LAMMPS_ERROR(with_coeffs("pair_coeff 1 1 kn -1 kt 2e6 e 0.7 mu 0.3"), "kn must be >= 0");
  EXPECT_LAMMPS_ERROR(with_coeffs("pair_coeff 1 1 kn 2e6 kt -1 e 0.7 mu 0.3"), "kt must be >= 0");
  EXPECT_LAMMPS_ERROR(with_coeffs("pair_coeff 1 1 kn 2e6 kt 2e6 e 0.7 mu -0.1"), "mu must be >= 0");
  EXPECT_LAMMPS_ERROR(with_coeffs("pair_coeff 1 1 " + kGood + " cohesion -5"), "cohesion must be >= 0");
  EXPECT_LAMMPS_ERROR(with_coeffs("pair_coeff 1 1 E_mod -1 nu 0.25 e 0.7 mu 0.3"), "E_mod must be >= 0");
}

TEST(PairErrors, PoissonRatioOutOfRange)
{
  EXPECT_LAMMPS_ERROR(with_coeffs("pair_coeff 1 1 E_mod 1e7 nu 0.6 e 0.7 mu 0.3"), "nu must be in \\(-1,0.5\\], got 0.6");
  EXPECT_LAMMPS_ERROR(with_coeffs("pair_coeff 1 1 E_mod 1e7 nu -1 e 0.7 mu 0.3"), "nu must be in \\(-1,0.5\\]");
}

TEST(PairErrors, UnknownKeywordsAndMissingValues)
{
  EXPECT_LAMMPS_ERROR(with_coeffs("pair_coeff 1 1 " + kGood + " stiffness 3"), "Unknown pair_coeff hertz/sjkr keyword: stiffness");
  EXPECT_LAMMPS_ERROR(with_coeffs("pair_coeff 1 1 kn 2e6 kt 2e6 e 0.7 mu"), "Missing value for pair_coeff hertz/sjkr keyword mu");
  EXPECT_LAMMPS_ERROR(with_coeffs("pair_coeff 1 1 kn 2e6 kt 2e6 mu 0.3"), "keyword e is required");
  EXPECT_LAMMPS_ERROR(with_coeffs("pair_coeff 1 1 kn 2e6 e 0.7 mu 0.3"), "keyword kt is required");
  EXPECT_LAMMPS_ERROR(with_coeffs("pair_coeff 1 1 kn 2e6 kt 2e6 E_mod 1e7 nu 0.2 e 0.7 mu 0.3"), "either kn/kt or E_mod/nu");
  EXPECT_LAMMPS_ERROR(with_coeffs("pair_coeff 1 1 kn abc kt 2e6 e 0.7 mu 0.3"), "Expected floating point parameter.*abc");
  EXPECT_LAMMPS_ERROR(kBox + "pair_style hertz/sjkr tangential_reduce maybe\n", "Expected boolean parameter.*maybe");
  EXPECT_LAMMPS_ERROR(kBox + "pair_style hertz/sjkr dt_check -1\n", "dt_check fraction must be > 0");
  EXPECT_LAMMPS_ERROR(kBox + "pair_style hertz/sjkr vmax 0\n", "vmax must be > 0");
  EXPECT_LAMMPS_ERROR(kBox + "pair_style hertz/sjkr damping 3\n", "Unknown pair_style hertz/sjkr keyword: damping");
  EXPECT_LAMMPS_ERROR(kBox + "pair_style hertz/sjkr vmax\n", "Illegal pair_style hertz/sjkr vmax command: missing argument");
}

TEST(PairErrors, MissingPairAtInitNamesThePair)
{
  const std::string base = kBox + "pair_style hertz/sjkr\n";
  EXPECT_LAMMPS_ERROR(base + "pair_coeff 1 1 " + kGood + "\npair_coeff 2 2 " + kGood + "\nrun 0\n",
                      "coefficients for type pair 1 2 are not set");
  EXPECT_LAMMPS_ERROR(base + "pair_coeff 1 1 " + kGood + "\npair_coeff 1 2 " + kGood + "\nrun 0\n",
                      "coefficients for type pair 2 2 are not set");
}

TEST(PairErrors, FileProblems)
{
  const std::string pot = granlube_test::potentials_dir() + "/paper_table2.sjkr";
  const std::string base = kBox + "pair_style hertz/sjkr\n";
  EXPECT_LAMMPS_ERROR(base + "pair_coeff * * " + pot + " bulk gravel\n",
                      "has no entry for species pair bulk gravel \\(types 1 2\\)");
  EXPECT_LAMMPS_ERROR(base + "pair_coeff * * " + pot + " bulk\n",
                      "needs one species name \\(or NULL\\) per atom type: 1 given for 2 types");
  EXPECT_LAMMPS_ERROR(base + "pair_coeff * * /nonexistent/file.sjkr bulk lube\n",
                      "Error reading hertz/sjkr file.*/nonexistent/file.sjkr");
  EXPECT_LAMMPS_ERROR(base + "pair_coeff 1 1 " + pot + " bulk lube\n",
                      "Unknown pair_coeff hertz/sjkr keyword");
  // a bad value in the file names the file and the type pair
  const std::string dir = granlube_test::shared_tempdir();
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me == 0) {
    FILE *fp = fopen((dir + "/bad.sjkr").c_str(), "w");
    fputs("# DATE: 2026-12-13 UNITS: lj\nbulk bulk 1e6 1e6 1.5 0.3 0\n", fp);
    fclose(fp);
    fp = fopen((dir + "/short.sjkr").c_str(), "w");
    fputs("# DATE: 2026-12-13 UNITS: lj\nbulk bulk 1e6 1e6 0.5 0.3\n", fp);
    fclose(fp);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  EXPECT_LAMMPS_ERROR(base + "pair_coeff * * " + dir + "/bad.sjkr bulk NULL\n",
                      "bad.sjkr types 1 1 \\(bulk bulk\\): e must be in \\(0,1\\], got 1.5");
  EXPECT_LAMMPS_ERROR(base + "pair_coeff * * " + dir + "/short.sjkr bulk lube\n",
                      "Error reading hertz/sjkr file .*short.sjkr.*6/7 parameters");
  MPI_Barrier(MPI_COMM_WORLD);
  if (me == 0) std::system(("rm -rf " + dir).c_str());
  // NULL leaves the type to another pair style; here nothing sets it
  EXPECT_LAMMPS_ERROR(base + "pair_coeff * * " + pot + " bulk NULL\nrun 0\n",
                      "type pair 1 2 are not set");
}

TEST(PairErrors, WrongAtomStyleOrGhostVelocity)
{
  EXPECT_LAMMPS_ERROR(R"(
units lj
atom_style atomic
region box block -2 2 -2 2 -2 2
create_box 1 box
create_atoms 1 single 0 0 0
mass 1 1.0
comm_modify vel yes
pair_style hertz/sjkr
pair_coeff 1 1 kn 2e6 kt 2e6 e 0.7 mu 0.3
run 0
)",
                      "requires atom style sphere");
  EXPECT_LAMMPS_ERROR(R"(
units lj
atom_style sphere
region box block -2 2 -2 2 -2 2
create_box 1 box
create_atoms 1 single 0 0 0
pair_style hertz/sjkr
pair_coeff 1 1 kn 2e6 kt 2e6 e 0.7 mu 0.3
run 0
)",
                      "requires ghost atoms store velocity: use 'comm_modify vel yes'");
}
