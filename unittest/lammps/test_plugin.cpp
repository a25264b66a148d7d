// The LAMMPS we build against and load into, and the plugin registration.
#include "lammps_fixture.h"

#include "force.h"
#include "modify.h"
#include "version.h"

#include <cstdio>

using granlube_test::Lammps;

TEST(Plugin, LibraryIsThePinnedLammps)
{
  // the library linked at run time, not a system liblammps.so.0 of another version
  Lammps lmp;
  EXPECT_STREQ(lmp.get()->version, "4 Feb 2025");
  EXPECT_STREQ(LAMMPS_VERSION, "4 Feb 2025");
  EXPECT_TRUE(LAMMPS_NS::LAMMPS::is_installed_pkg("GRANULAR"));
  EXPECT_TRUE(LAMMPS_NS::LAMMPS::is_installed_pkg("PLUGIN"));
}

TEST(Plugin, ExecutableReportsVersionAndPackages)
{
  const std::string lmp = GRANLUBE_LMP;
  if (lmp.empty()) GTEST_SKIP() << "no LAMMPS executable configured";
  FILE *p = popen((lmp + " -h").c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof(buf), p)) > 0) out.append(buf, n);
  pclose(p);
  EXPECT_NE(out.find("4 Feb 2025"), std::string::npos);
  EXPECT_TRUE(std::regex_search(out, std::regex("Installed packages:[^]*\\bGRANULAR\\b")));
  EXPECT_TRUE(std::regex_search(out, std::regex("Installed packages:[^]*\\bPLUGIN\\b")));
}

TEST(Plugin, RegistersAllStyles)
{
  Lammps lmp;
  auto *force = lmp.get()->force;
  auto *modify = lmp.get()->modify;
  EXPECT_EQ(force->pair_map->count("hertz/sjkr"), 1U);
  // the pinned LAMMPS has OPENMP, so CMake builds the /omp variant by default
  EXPECT_EQ(force->pair_map->count("hertz/sjkr/omp"),
            LAMMPS_NS::LAMMPS::is_installed_pkg("OPENMP") ? 1U : 0U);
  EXPECT_EQ(modify->compute_map->count("coverage/atom"), 1U);
  EXPECT_EQ(modify->compute_map->count("contact/types"), 1U);
  EXPECT_EQ(modify->compute_map->count("contact/types/atom"), 1U);
  EXPECT_EQ(modify->fix_map->count("NEIGH_HISTORY/HERTZ_SJKR"), 1U);
  lmp.cmd("plugin list");
}
