/*---------------------------------------------------------------------------*\
    CFD-DEM erosion toolkit -- coupling library

Class
    Foam::momentumCouplingModels::implicit

Description
    The liquid momentum source equal and opposite to the drag,
        S = sum_p K_p (v_p - u_f,p) / V_c,
    split into an implicit part Ksl (Us - U) (Ksl = sum K / V, Us the
    K-weighted particle velocity) and an explicit correction fCorr for the
    liquid velocity interpolated to the particle, so that the balance is
    exact at evaluation. Ksl and Us are written with the fields.

\*---------------------------------------------------------------------------*/

#ifndef momentumCouplingModels_implicit_H
#define momentumCouplingModels_implicit_H

#include "momentumCouplingModel.H"
#include "DynamicList.H"

namespace Foam
{
namespace momentumCouplingModels
{

class implicit
:
    public momentumCouplingModel
{
        volScalarField Ksl_;
        volVectorField Us_;
        volVectorField fCorr_;
        //- Cells that hold a particle this step (the source's support)
        labelList particleCells_;
        DynamicList<label> stepCells_;

public:

    TypeName("implicit");

    implicit(const fvMesh& mesh, scalar rhoF);

    void reset() override;

    void add(label c, scalar K, const vector& v, const vector& uf, const vector& Ucell) override
    {
        const scalar V = mesh_.V()[c];
        stepCells_.append(c);
        Ksl_[c] += K/V;
        Us_[c] += K*v/V;
        fCorr_[c] += K*(uf - Ucell)/V;
    }

    void finish() override;

    tmp<fvVectorMatrix> source(volVectorField& U) const override;

    vector total(const volVectorField& U) const override;
};

} // End namespace momentumCouplingModels
} // End namespace Foam

#endif
