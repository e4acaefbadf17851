#include "recorderBase.H"

#include <stdexcept>

#include "lammps.h"
#include "atom.h"
#include "input.h"
#include "update.h"
#include "modify.h"
#include "fix.h"
#include "neighbor.h"

namespace demCore
{

RecorderBase::RecorderBase(LAMMPS_NS::LAMMPS* lmp, const RecorderSettings& settings)
:
    lmp_(lmp),
    settings_(settings)
{}


void RecorderBase::definePerParticleState(const std::string& id, int nValues)
{
    if (lmp_->modify->find_fix(id.c_str()) >= 0) return;  // re-attached (e.g. after a restart)
    std::string cmd = "fix " + id + " all property/atom " + id + " vector yes no no";
    for (int k = 0; k < nValues; ++k) cmd += " 0";
    lmp_->input->one(cmd.c_str());
}


double** RecorderBase::stateArray(const std::string& id) const
{
    const int ifix = lmp_->modify->find_fix(id.c_str());
    if (ifix < 0)
    {
        throw std::runtime_error("demCore: per-particle state fix " + id + " is missing");
    }
    return lmp_->modify->fix[ifix]->array_atom;
}


RecorderBase::AtomOrder RecorderBase::atomOrder() const
{
    return AtomOrder::of(lmp_);
}


double RecorderBase::maxDrift() const
{
    const LAMMPS_NS::Neighbor& n = *lmp_->neighbor;
    return n.dist_check == 1 && n.every == 1 && n.delay == 0 ? 0.5*n.skin : -1.0;
}


double RecorderBase::layerCode(int i) const
{
    return double(lmp_->atom->type[i]);
}


double RecorderBase::timeAt(long step) const
{
    const LAMMPS_NS::Update& u = *lmp_->update;
    // step x dt: the DEM step is constant in the toolkit's inputs, and LIGGGHTS'
    // read_restart does not carry its elapsed-time bookkeeping over
    return double(step)*u.dt;
}

} // End namespace demCore
