/*---------------------------------------------------------------------------*\
    CFD-DEM erosion toolkit -- coupling library

Class
    Foam::forceModels::pressureGradient

Description
    The liquid's pressure gradient on the particle's volume, explicit:
    f = -rho_f V_p grad(p) at the particle (particleField: interpolated at
    its centre or its cell's value; p kinematic, as the incompressible
    solvers hold it).

\*---------------------------------------------------------------------------*/

#ifndef forceModels_pressureGradient_H
#define forceModels_pressureGradient_H

#include "forceModel.H"

namespace Foam
{
namespace forceModels
{

class pressureGradient
:
    public forceModel
{
        particleField gradP_;

public:

    TypeName("pressureGradient");

    pressureGradient(const dictionary& dict, const fvMesh& mesh);

    void correct(const volVectorField& U, const volScalarField& p) override
    {
        gradP_.reset(fvc::grad(p), interpolate_);
    }

    void add(const particleState& s, scalar& K, vector& f) const override
    {
        f -= rhoF_*s.Vp*gradP_.at(s);
    }
};

} // End namespace forceModels
} // End namespace Foam

#endif
