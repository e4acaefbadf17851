/*---------------------------------------------------------------------------*\
    CFD-DEM erosion toolkit -- coupling library

Class
    Foam::ddtAlphaModel

Description
    The continuity source d(alpha)/dt of the two-way coupling (Model A,
    Eq. 28), run-time selectable in constant/couplingProperties:
    \verbatim
        ddtAlpha   particleFlux;   // particleFlux (default) | timeDerivative
    \endverbatim
        particleFlux    div(alpha_p u_p), from the particle volume flux the
                        void fraction model deposits (smooth in time)
        timeDerivative  (alpha^n+1 - alpha^n)/dt of the void fraction (jumps
                        as particle volume moves from cell to cell; zero in
                        the first step and after a resume)
    (cfdemCloud.H describes both and what they conserve.)

SourceFiles
    ddtAlphaModel.C

\*---------------------------------------------------------------------------*/

#ifndef ddtAlphaModel_H
#define ddtAlphaModel_H

#include "fvCFD.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

namespace Foam
{

class ddtAlphaModel
{
protected:

        const fvMesh& mesh_;

public:

    TypeName("ddtAlphaModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        ddtAlphaModel,
        dictionary,
        (const fvMesh& mesh),
        (mesh)
    );

    explicit ddtAlphaModel(const fvMesh& mesh);

    //- The form named by the keyword ddtAlpha (default particleFlux)
    static autoPtr<ddtAlphaModel> New(const dictionary& dict, const fvMesh& mesh);

    virtual ~ddtAlphaModel() = default;

    //- Whether the void fraction model must deposit the particle volume
    //  flux (sum of V_p v_p per cell) for this form
    virtual bool needsVolumeFlux() const
    {
        return false;
    }

    //- d(alpha)/dt of this step from the void fraction and the deposited
    //  volume flux VUcell [m3 m/s per cell]; first: the first step of a run
    virtual void correct
    (
        volScalarField& ddtAlpha,
        const volScalarField& alpha,
        const vectorField& VUcell,
        bool first
    ) = 0;
};

} // End namespace Foam

#endif
