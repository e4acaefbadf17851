/*---------------------------------------------------------------------------*\
    demCore: the DEM side of the CFD-DEM erosion toolkit (plain C++17, MPI, LIGGGHTS)

Description
    demCore::AtomOrder: when LIGGGHTS last re-built its neighbour lists.
    Local and ghost atom indices (and the ghosts themselves) only change
    then, so caches of atom indices stay valid for as long as the stamp does.

\*---------------------------------------------------------------------------*/

#ifndef demCore_atomOrder_H
#define demCore_atomOrder_H

#include "lammps.h"
#include "atom.h"
#include "neighbor.h"

namespace demCore
{

struct AtomOrder
{
    long lastBuild = -1;
    long builds = -1;
    int nLocal = -1;
    int nGhost = -1;

    bool operator==(const AtomOrder& o) const
    {
        return lastBuild == o.lastBuild && builds == o.builds && nLocal == o.nLocal && nGhost == o.nGhost;
    }

    bool operator!=(const AtomOrder& o) const { return !(*this == o); }

    //- The current stamp of a LIGGGHTS instance
    static AtomOrder of(LAMMPS_NS::LAMMPS* lmp)
    {
        const LAMMPS_NS::Neighbor& n = *lmp->neighbor;
        return {long(n.lastcall), long(n.ncalls), lmp->atom->nlocal, lmp->atom->nghost};
    }
};

} // End namespace demCore

#endif
