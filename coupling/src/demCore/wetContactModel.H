/*---------------------------------------------------------------------------*\
    demCore: the DEM side of the CFD-DEM erosion toolkit (plain C++17, MPI, LIGGGHTS)

Class
    demCore::WetContactModel

Description
    Run-time selectable model of the liquid film between a particle and a
    wall or another particle, chosen by name (WetContactSettings::model), in
    the spirit of OpenFOAM's run-time selection tables: each model registers
    a factory under its name in table(); New() builds the named one, or none
    for "none" (the paper's dry contacts), and names the allowed models in
    its error otherwise.

    The model adds its forces every DEM step through its own fix external
    pf/callback (post_force, after the pair and wall forces), which LIGGGHTS
    adds to the per-atom force before the second half-step.

SourceFiles
    wetContactModel.C

\*---------------------------------------------------------------------------*/

#ifndef demCore_wetContactModel_H
#define demCore_wetContactModel_H

#include <mpi.h>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "wetContactSettings.H"

namespace LAMMPS_NS
{
class LAMMPS;
}

namespace demCore
{

class WetContactModel
{
public:

    using Factory = std::function
    <
        std::unique_ptr<WetContactModel>(LAMMPS_NS::LAMMPS*, MPI_Comm, const WetContactSettings&)
    >;

    //- The run-time selection table: model name -> factory
    static std::map<std::string, Factory>& table();

    //- Register a model (a static object of each model's .C does it)
    struct Add
    {
        Add(const std::string& name, Factory factory) { table()[name] = std::move(factory); }
    };

    //- The model the settings name; nullptr for "none"
    static std::unique_ptr<WetContactModel> New(void* lmp, MPI_Comm comm, const WetContactSettings& settings);

    WetContactModel(LAMMPS_NS::LAMMPS* lmp, MPI_Comm comm, const WetContactSettings& settings);
    virtual ~WetContactModel() = default;

    //- Write the model's totals (collective)
    virtual void finish(const std::string& outputDir) {}

protected:

    LAMMPS_NS::LAMMPS* lmp_;
    MPI_Comm comm_;
    WetContactSettings settings_;

    //- The film forces of the local atoms at step (fExt is zeroed before)
    virtual void addForces(long step, int nLocal, double** fExt) = 0;

private:

    static void callback(void* self, std::int64_t step, int nLocal, int* tag, double** x, double** fExt);
};

} // End namespace demCore

#endif
