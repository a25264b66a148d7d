/* -*- c++ -*- ----------------------------------------------------------
   granlube: compute contact/types/atom, the per-atom output of
   contact/types: contacts of each atom with each type, then their total.
------------------------------------------------------------------------- */

#ifndef LMP_COMPUTE_CONTACT_TYPES_ATOM_H
#define LMP_COMPUTE_CONTACT_TYPES_ATOM_H

#include "compute_contact_types.h"

namespace LAMMPS_NS {

class ComputeContactTypesAtom : public ComputeContactTypes {
 public:
  ComputeContactTypesAtom(class LAMMPS *, int, char **);
};

}    // namespace LAMMPS_NS

#endif
