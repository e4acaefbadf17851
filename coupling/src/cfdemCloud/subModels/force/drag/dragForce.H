/*---------------------------------------------------------------------------*\
    CFD-DEM erosion toolkit -- coupling library

Class
    Foam::forceModels::drag

Description
    The drag of the liquid, implicit: K from the law named by dragModel in
    couplingProperties (dragModel.H), at the particle's slip, void fraction
    and local viscosity (Eq. 5-7 for DallaValle).

\*---------------------------------------------------------------------------*/

#ifndef forceModels_drag_H
#define forceModels_drag_H

#include "forceModel.H"
#include "dragModel.H"

namespace Foam
{
namespace forceModels
{

class drag
:
    public forceModel
{
        autoPtr<dragModel> law_;

public:

    TypeName("drag");

    drag(const dictionary& dict, const fvMesh& mesh);

    void add(const particleState& s, scalar& K, vector& f) const override
    {
        K += law_->K(s.d, mag(s.ur), s.alpha, rhoF_, s.muF);
    }

    bool usesVoidFraction() const override
    {
        return law_->usesVoidFraction();
    }

    word description() const override
    {
        return word("drag(" + law_->type() + ")");
    }
};

} // End namespace forceModels
} // End namespace Foam

#endif
