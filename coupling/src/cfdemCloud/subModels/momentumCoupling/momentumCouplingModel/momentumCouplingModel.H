/*---------------------------------------------------------------------------*\
    CFD-DEM erosion toolkit -- coupling library

Class
    Foam::momentumCouplingModel

Description
    How the particles' drag returns to the liquid's momentum equation (two-way),
    run-time selectable in constant/couplingProperties:
    \verbatim
        momentumCoupling   implicit;   // the only one so far (default)
    \endverbatim
    cfdemCloud adds each particle's implicit coefficient K, velocity and the
    liquid velocity interpolated to it; the model holds the cell fields and
    gives the source of the liquid's momentum equation and its total.

SourceFiles
    momentumCouplingModel.C

\*---------------------------------------------------------------------------*/

#ifndef momentumCouplingModel_H
#define momentumCouplingModel_H

#include "fvCFD.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

namespace Foam
{

class momentumCouplingModel
{
protected:

        const fvMesh& mesh_;
        //- Liquid density [kg/m3]: the source is kinematic
        const scalar rhoF_;

public:

    TypeName("momentumCouplingModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        momentumCouplingModel,
        dictionary,
        (const fvMesh& mesh, scalar rhoF),
        (mesh, rhoF)
    );

    momentumCouplingModel(const fvMesh& mesh, scalar rhoF);

    //- The scheme named by the keyword momentumCoupling (default implicit)
    static autoPtr<momentumCouplingModel> New
    (
        const dictionary& dict,
        const fvMesh& mesh,
        scalar rhoF
    );

    virtual ~momentumCouplingModel() = default;

    //- Start a coupling step: forget the last step's particles
    virtual void reset() = 0;

    //- One particle in cell c: its implicit coefficient K [kg/s], velocity
    //  v, the liquid velocity uf interpolated to it and the cell's U
    virtual void add
    (
        label c,
        scalar K,
        const vector& v,
        const vector& uf,
        const vector& Ucell
    ) = 0;

    //- After the last particle of the step
    virtual void finish() = 0;

    //- Kinematic momentum source on the liquid
    virtual tmp<fvVectorMatrix> source(volVectorField& U) const = 0;

    //- The total force the source puts on the liquid with the current U [N]
    virtual vector total(const volVectorField& U) const = 0;
};

} // End namespace Foam

#endif
