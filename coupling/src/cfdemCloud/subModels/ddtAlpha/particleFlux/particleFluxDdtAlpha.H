/*---------------------------------------------------------------------------*\
    CFD-DEM erosion toolkit -- coupling library

Class
    Foam::ddtAlphaModels::particleFlux

Description
    d(alpha)/dt = -d(alpha_p)/dt = div(alpha_p u_p): the particle phase's
    continuity, with the particle volume flux J_s = alpha_p u_p deposited
    with the void fraction's own shares. J_s = 0 on walls; through the other
    patches the particle volume leaves and never enters (the particles are
    inserted inside the domain).

\*---------------------------------------------------------------------------*/

#ifndef ddtAlphaModels_particleFlux_H
#define ddtAlphaModels_particleFlux_H

#include "ddtAlphaModel.H"

namespace Foam
{
namespace ddtAlphaModels
{

class particleFlux
:
    public ddtAlphaModel
{
        //- Particle volume flux alpha_p u_p [m/s]
        volVectorField Js_;

public:

    TypeName("particleFlux");

    explicit particleFlux(const fvMesh& mesh);

    bool needsVolumeFlux() const override
    {
        return true;
    }

    void correct
    (
        volScalarField& ddtAlpha,
        const volScalarField& alpha,
        const vectorField& VUcell,
        bool first
    ) override;
};

} // End namespace ddtAlphaModels
} // End namespace Foam

#endif
