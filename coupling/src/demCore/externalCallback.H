/*---------------------------------------------------------------------------*\
    demCore: the DEM side of the CFD-DEM erosion toolkit (plain C++17, MPI, LIGGGHTS)

Description
    demCore::attachExternalCallback: define a "fix ID all external
    pf/callback 1 1" (unless it exists, e.g. after a restart) and register a
    per-step callback on it. LIGGGHTS calls it at post_force, after the fixes
    defined before it, and adds the callback's fExt to the per-atom force, so
    a callback that only observes must leave fExt zero (zeroExternal).

\*---------------------------------------------------------------------------*/

#ifndef demCore_externalCallback_H
#define demCore_externalCallback_H

#include <stdexcept>
#include <string>

#include "lammps.h"
#include "input.h"
#include "modify.h"
#include "fix_external.h"

namespace demCore
{

inline void attachExternalCallback
(
    LAMMPS_NS::LAMMPS* lmp,
    const std::string& fixId,
    LAMMPS_NS::FixExternal::FnPtr callback,
    void* self
)
{
    LAMMPS_NS::Modify& modify = *lmp->modify;
    if (modify.find_fix(fixId.c_str()) < 0)
    {
        const std::string cmd = "fix " + fixId + " all external pf/callback 1 1";
        lmp->input->one(cmd.c_str());
    }
    auto* fix = dynamic_cast<LAMMPS_NS::FixExternal*>(modify.fix[modify.find_fix(fixId.c_str())]);
    if (!fix)
    {
        throw std::runtime_error("demCore: fix " + fixId + " is not a fix external");
    }
    fix->set_callback(callback, self);
}


//- Zero the external force of the local atoms
inline void zeroExternal(int nLocal, double** fExt)
{
    for (int i = 0; i < nLocal; ++i)
    {
        fExt[i][0] = fExt[i][1] = fExt[i][2] = 0;
    }
}

} // End namespace demCore

#endif
