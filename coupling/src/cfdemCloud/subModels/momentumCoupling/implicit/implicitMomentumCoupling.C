#include "implicitMomentumCoupling.H"
#include "addToRunTimeSelectionTable.H"
#include "fvmSup.H"

namespace Foam
{
namespace momentumCouplingModels
{
    defineTypeNameAndDebug(implicit, 0);
    addToRunTimeSelectionTable(momentumCouplingModel, implicit, dictionary);
}
}

Foam::momentumCouplingModels::implicit::implicit(const fvMesh& mesh, scalar rhoF)
:
    momentumCouplingModel(mesh, rhoF),
    Ksl_
    (
        IOobject("Ksl", mesh.time().timeName(), mesh,
                 IOobject::NO_READ, IOobject::AUTO_WRITE),
        mesh,
        dimensionedScalar(dimDensity/dimTime, Zero)
    ),
    Us_
    (
        IOobject("Us", mesh.time().timeName(), mesh,
                 IOobject::NO_READ, IOobject::AUTO_WRITE),
        mesh,
        dimensionedVector(dimVelocity, Zero)
    ),
    fCorr_
    (
        IOobject("fCorr", mesh.time().timeName(), mesh,
                 IOobject::NO_READ, IOobject::NO_WRITE),
        mesh,
        dimensionedVector(dimForce/dimVol, Zero)
    )
{}


void Foam::momentumCouplingModels::implicit::reset()
{
    // the source fields are non-zero in the cells of the last step's
    // particles only
    scalarField& Ksl = Ksl_.primitiveFieldRef();
    vectorField& Us = Us_.primitiveFieldRef();
    vectorField& fCorr = fCorr_.primitiveFieldRef();
    for (const label c : particleCells_)
    {
        Ksl[c] = 0;
        Us[c] = Zero;
        fCorr[c] = Zero;
    }
    stepCells_.clear();
}


void Foam::momentumCouplingModels::implicit::finish()
{
    particleCells_.transfer(stepCells_);
    inplaceUniqueSort(particleCells_);
    scalarField& Ksl = Ksl_.primitiveFieldRef();
    vectorField& Us = Us_.primitiveFieldRef();
    for (const label c : particleCells_)
    {
        if (Ksl[c] > 0)
        {
            Us[c] /= Ksl[c];
        }
    }
    Ksl_.correctBoundaryConditions();
    Us_.correctBoundaryConditions();
}


Foam::tmp<Foam::fvVectorMatrix>
Foam::momentumCouplingModels::implicit::source(volVectorField& U) const
{
    tmp<fvVectorMatrix> tS(new fvVectorMatrix(U, dimVol*dimVelocity/dimTime));
    const dimensionedScalar rho("rho", dimDensity, rhoF_);
    tS.ref() -= fvm::Sp(Ksl_/rho, U);
    tS.ref() += Ksl_/rho*Us_ - fCorr_/rho;
    return tS;
}


Foam::vector Foam::momentumCouplingModels::implicit::total(const volVectorField& U) const
{
    const scalarField& V = mesh_.V();
    vector s(Zero);
    for (const label c : particleCells_)
    {
        s += V[c]*(Ksl_[c]*(Us_[c] - U[c]) - fCorr_[c]);
    }
    reduce(s, sumOp<vector>());
    return s;
}
