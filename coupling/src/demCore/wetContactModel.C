#include "wetContactModel.H"

#include <stdexcept>

#include "externalCallback.H"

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
    attachExternalCallback(lmp_, wetFixId, &WetContactModel::callback, this);
}


void WetContactModel::callback(void* self, std::int64_t step, int nLocal, int*, double**, double** fExt)
{
    zeroExternal(nLocal, fExt);
    static_cast<WetContactModel*>(self)->addForces(long(step), nLocal, fExt);
}

} // End namespace demCore
