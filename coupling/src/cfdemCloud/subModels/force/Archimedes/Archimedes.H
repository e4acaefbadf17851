/*---------------------------------------------------------------------------*\
    CFD-DEM erosion toolkit -- coupling library

Class
    Foam::forceModels::Archimedes

Description
    Buoyancy of the particle in the liquid at rest, explicit:
    f = -rho_f V_p g (g: couplingProperties g, default (0 0 -9.81)).

\*---------------------------------------------------------------------------*/

#ifndef forceModels_Archimedes_H
#define forceModels_Archimedes_H

#include "forceModel.H"

namespace Foam
{
namespace forceModels
{

class Archimedes
:
    public forceModel
{
        const vector g_;

public:

    TypeName("Archimedes");

    Archimedes(const dictionary& dict, const fvMesh& mesh);

    void add(const particleState& s, scalar& K, vector& f) const override
    {
        f -= rhoF_*s.Vp*g_;
    }
};

} // End namespace forceModels
} // End namespace Foam

#endif
