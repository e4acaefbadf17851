#include "wetContactModel.H"

#include <stdexcept>

#include "lammps.h"
#include "input.h"
#include "modify.h"
#include "fix.h"
#include "fix_external.h"

namespace demCore
{

static const char* const wetFixId = "demCoreWetContacts";


std::map<std::string, WetContactModel::Factory>& WetContactModel::table()
{
    static std::map<std::string, Factory> models;
    return models;
}


std::unique_ptr<WetContactModel> WetContactModel::New
(
    void* lmp,
    MPI_Comm comm,
    const WetContactSettings& settings
)
{
    if (settings.model == "none") return nullptr;
    const auto it = table().find(settings.model);
    if (it == table().end())
    {
        std::string allowed = "none";
        for (const auto& kv : table()) allowed += ", " + kv.first;
        throw std::runtime_error("wet-contact model '" + settings.model + "' is not known; allowed: " + allowed);
    }
    return it->second(static_cast<LAMMPS_NS::LAMMPS*>(lmp), comm, settings);
}


WetContactModel::WetContactModel(LAMMPS_NS::LAMMPS* lmp, MPI_Comm comm, const WetContactSettings& settings)
:
    lmp_(lmp),
    comm_(comm),
    settings_(settings)
{
    LAMMPS_NS::Modify& modify = *lmp_->modify;
    if (modify.find_fix(wetFixId) < 0)
    {
        const std::string cmd = std::string("fix ") + wetFixId + " all external pf/callback 1 1";
        lmp_->input->one(cmd.c_str());
    }
    auto* fix = dynamic_cast<LAMMPS_NS::FixExternal*>(modify.fix[modify.find_fix(wetFixId)]);
    if (!fix)
    {
        throw std::runtime_error(std::string("demCore: fix ") + wetFixId + " is not a fix external");
    }
    fix->set_callback(&WetContactModel::callback, this);
}


void WetContactModel::callback(void* self, std::int64_t step, int nLocal, int*, double**, double** fExt)
{
    for (int i = 0; i < nLocal; ++i)
    {
        fExt[i][0] = fExt[i][1] = fExt[i][2] = 0;
    }
    static_cast<WetContactModel*>(self)->addForces(long(step), nLocal, fExt);
}

} // End namespace demCore
