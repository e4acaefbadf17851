/*---------------------------------------------------------------------------*\
    CFD-DEM erosion toolkit -- coupling library

Class
    Foam::forceModels::virtualMass

Description
    The liquid's added mass on an accelerating particle, split in its two
    parts (Maxey & Riley 1983; Auton, Hunt & Prud'homme 1988):

        (m + C_M rho_f V) dv/dt = F + C_M rho_f V Du/Dt

    - the inertia C_M rho_f V of the liquid the particle carries along is
      the DEM's: the case renderer gives LIGGGHTS the density
      rho_p + C_M rho_f (and scales its gravity by rho_p over it, so the
      weight stays rho_p V g), which every DEM force then accelerates;
    - this model adds the other part, the liquid's own acceleration at the
      particle (particleField: interpolated at its centre or its cell's
      value), explicit over the coupling interval:
          f = C_M rho_f V_p Du/Dt,   Du/Dt = dU/dt + (U . grad) U,
      dU/dt differenced between the liquids of the last two coupling steps
      (the particles move before the liquid is solved again; zero in
      frozenFlow, where the liquid does not change).

    C_M is virtualMassCoeffs.coefficient (0.5: a sphere in an unbounded
    liquid); the case's coupling.added_mass sets it and the DEM's density
    together. The force is not returned to the liquid, so twoWay coupling
    is refused.

SourceFiles
    virtualMass.C

\*---------------------------------------------------------------------------*/

#ifndef forceModels_virtualMass_H
#define forceModels_virtualMass_H

#include "forceModel.H"

namespace Foam
{
namespace forceModels
{

class virtualMass
:
    public forceModel
{
        //- C_M
        const scalar coefficient_;

        //- The liquid's acceleration Du/Dt [m/s2]
        particleField DUDt_;

        //- The liquid of the last correct() and its time (for dU/dt)
        autoPtr<volVectorField> Uprev_;
        scalar tPrev_ = 0;

public:

    TypeName("virtualMass");

    virtualMass(const dictionary& dict, const fvMesh& mesh);

    void correct(const volVectorField& U, const volScalarField& p) override;

    void add(const particleState& s, scalar& K, vector& f) const override
    {
        f += coefficient_*rhoF_*s.Vp*DUDt_.at(s);
    }

    word description() const override
    {
        return type() + "(C_M " + name(coefficient_) + ")";
    }
};

} // End namespace forceModels
} // End namespace Foam

#endif
