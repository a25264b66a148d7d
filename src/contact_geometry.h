/* granlube: geometry of two touching spheres, independent of any force model.
   Pure inline functions with no LAMMPS types, shared by the contact kernel
   (contact_hertz_sjkr.h), the computes and the unit tests. */

#ifndef GRANLUBE_CONTACT_GEOMETRY_H
#define GRANLUBE_CONTACT_GEOMETRY_H

#include <cmath>

namespace granlube {
namespace contact {

constexpr double pi = 3.14159265358979323846;

// The contact test shared by the pair style and the computes: r < R_i + R_j.
// Returns the squared centre distance in rsq.
inline bool touching(const double *xi, const double *xj, double ri, double rj, double &rsq)
{
  const double dx = xi[0] - xj[0], dy = xi[1] - xj[1], dz = xi[2] - xj[2];
  rsq = dx * dx + dy * dy + dz * dz;
  const double radsum = ri + rj;
  return rsq < radsum * radsum;
}

inline double effective_radius(double ri, double rj) { return ri * rj / (ri + rj); }

inline double effective_mass(double mi, double mj) { return mi * mj / (mi + mj); }

// Area of the lens where two spheres of radii ri, rj overlap at centre distance r
// (the circle of intersection): (pi/4)((ri+rj)^2 - r^2)(r^2 - (ri-rj)^2)/r^2.
// Zero when the spheres do not touch or one lies wholly inside the other.
// The same from the squared distance and its inverse (the pair loop has both).
inline double lens_area_rsq(double ri, double rj, double rsq, double inv_rsq)
{
  const double sum = ri + rj;
  const double diff = ri - rj;
  if (rsq >= sum * sum || rsq <= diff * diff) return 0.0;
  return 0.25 * pi * (sum * sum - rsq) * (rsq - diff * diff) * inv_rsq;
}

inline double lens_area(double ri, double rj, double r)
{
  return lens_area_rsq(ri, rj, r * r, 1.0 / (r * r));
}

// Fraction of the surface of sphere i covered by the projected circle of j
inline double coverage_projected(double ri, double rj) { return rj * rj / (4.0 * ri * ri); }

// Fraction of the surface of sphere i inside sphere j (spherical cap of i cut by
// the plane of intersection): h/(2 ri), h = ri - (r^2 + ri^2 - rj^2)/(2r).
// A sphere wholly inside j is covered entirely; a point-sized or engulfed j
// covers nothing (at r = 0 the plane of intersection is undefined).
inline double coverage_cap(double ri, double rj, double r)
{
  if (r >= ri + rj) return 0.0;
  if (r <= std::fabs(ri - rj)) return (rj > ri) ? 1.0 : 0.0;
  const double h = ri - (r * r + ri * ri - rj * rj) / (2.0 * r);
  return h / (2.0 * ri);
}

}    // namespace contact
}    // namespace granlube

#endif
