/*---------------------------------------------------------------------------*\
    CFD-DEM erosion toolkit -- coupling library

Class
    Foam::forceModel

Description
    One force of the liquid on a particle, run-time selectable; cfdemCloud
    sums the list named in constant/couplingProperties, in its order, as
    CFDEMcoupling's forceModels:
    \verbatim
        forceModels (drag Archimedes);   // drag | Archimedes | pressureGradient | virtualMass
    \endverbatim
    A model adds to the particle's implicit coefficient K [kg/s] (the force
    K (u_f - v_p), applied implicitly by the DEM every DEM step and returned
    to the liquid as the momentum source) or to its explicit force f [N]
    (held over the coupling interval).

        drag              the drag law (dragModel: DallaValle, ...)       K
        Archimedes        buoyancy -rho_f V_p g                            f
        pressureGradient  -V_p grad(p) with p kinematic: -rho_f V_p grad p f
        virtualMass       the added mass's liquid part C_M rho_f V_p Du/Dt f
                          (its inertia part is the DEM's density)

    The liquid's fields are read at a particle as couplingProperties'
    interpolation says (interpolationSwitch): cellPoint-interpolated at its
    centre (true, the default, as CFDEMcoupling's interpolation switch), or
    the value of its cell (false); the cloud's liquid velocity, and the
    fields of pressureGradient and virtualMass (particleField), alike.

SourceFiles
    forceModel.C

\*---------------------------------------------------------------------------*/

#ifndef forceModel_H
#define forceModel_H

#include "fvCFD.H"
#include "autoPtr.H"
#include "PtrList.H"
#include "runTimeSelectionTables.H"
#include "interpolationCellPoint.H"
#include "cellPointWeight.H"

namespace Foam
{

//- What a force model sees of one particle in its cell
struct particleState
{
    label cell;
    //- The cellPoint weights of the particle's centre in its cell, computed
    //  once by the cloud (nullptr when interpolation is off)
    const cellPointWeight* weight;
    scalar d;          // diameter [m]
    scalar Vp;         // volume [m3]
    vector uf;         // liquid velocity at the particle [m/s]
    vector ur;         // slip u_f - v_p [m/s]
    scalar alpha;      // void fraction of the cell
    scalar muF;        // dynamic viscosity of the liquid in the cell [Pa s]
};


//- couplingProperties' interpolation (default true): the one reading of the
//  switch, for the cloud and the force models
bool interpolationSwitch(const dictionary& couplingProperties);


//- A vector field of the liquid as the particles read it: interpolated
//  (cellPoint) at the particle's centre, or its cell's value
class particleField
{
        tmp<volVectorField> field_;
        autoPtr<interpolationCellPoint<vector>> interpolation_;

public:

        //- Hold a new field (the interpolation of the old one is dropped
        //  first: it refers to the field)
        void reset(tmp<volVectorField>&& field, const bool interpolate)
        {
            interpolation_.clear();
            field_ = std::move(field);
            if (interpolate)
            {
                interpolation_.reset
                (
                    new interpolationCellPoint<vector>(field_())
                );
            }
        }

        vector at(const particleState& s) const
        {
            return interpolation_.valid() && s.weight
              ? interpolation_->interpolate(*s.weight)
              : field_()[s.cell];
        }
};


class forceModel
{
protected:

        const dictionary& dict_;
        const fvMesh& mesh_;
        //- Liquid density [kg/m3] (couplingProperties rhoFluid)
        const scalar rhoF_;
        //- Read the fields at the particle's centre (interpolationSwitch)
        const bool interpolate_;

public:

    TypeName("forceModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        forceModel,
        dictionary,
        (const dictionary& dict, const fvMesh& mesh),
        (dict, mesh)
    );

    // Constructors

        forceModel(const dictionary& dict, const fvMesh& mesh);

    // Selectors

        //- The model of one name
        static autoPtr<forceModel> New
        (
            const word& name,
            const dictionary& dict,
            const fvMesh& mesh
        );

        //- The list couplingProperties' forceModels names, in its order
        static PtrList<forceModel> NewList
        (
            const dictionary& dict,
            const fvMesh& mesh
        );

    //- Destructor
    virtual ~forceModel() = default;

    // Member Functions

        //- Once per coupling step, before the particles: the fields the
        //  model needs (U and the kinematic pressure p)
        virtual void correct(const volVectorField& U, const volScalarField& p)
        {}

        //- Add this force of one particle to its implicit coefficient K and
        //  its explicit force f
        virtual void add(const particleState& s, scalar& K, vector& f) const = 0;

        //- Whether the model reads the local void fraction
        virtual bool usesVoidFraction() const
        {
            return false;
        }

        //- One word for the log (the drag model adds its law)
        virtual word description() const
        {
            return type();
        }
};

} // End namespace Foam

#endif
