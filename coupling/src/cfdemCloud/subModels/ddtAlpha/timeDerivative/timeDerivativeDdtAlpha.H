/*---------------------------------------------------------------------------*\
    CFD-DEM erosion toolkit -- coupling library

Class
    Foam::ddtAlphaModels::timeDerivative

Description
    d(alpha)/dt = (alpha^n+1 - alpha^n)/dt of the deposited void fraction;
    zero in the first step and in the first step after a resume (no earlier
    void fraction: the particles were there before it).

\*---------------------------------------------------------------------------*/

#ifndef ddtAlphaModels_timeDerivative_H
#define ddtAlphaModels_timeDerivative_H

#include "ddtAlphaModel.H"

namespace Foam
{
namespace ddtAlphaModels
{

class timeDerivative
:
    public ddtAlphaModel
{
        //- The void fraction of the previous step
        scalarField alphaPrev_;

public:

    TypeName("timeDerivative");

    explicit timeDerivative(const fvMesh& mesh);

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
