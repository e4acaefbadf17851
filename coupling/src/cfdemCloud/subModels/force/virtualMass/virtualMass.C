#include "virtualMass.H"
#include "fvc.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace forceModels
{
    defineTypeNameAndDebug(virtualMass, 0);
    addToRunTimeSelectionTable(forceModel, virtualMass, dictionary);
}
}

namespace
{
    Foam::scalar addedMassCoefficient(const Foam::dictionary& dict)
    {
        if (dict.get<Foam::word>("couplingMode") == "twoWay")
        {
            FatalIOErrorInFunction(dict)
                << "forceModels virtualMass needs couplingMode frozenFlow or"
                << " oneWay: twoWay would have to return the virtual-mass"
                << " force to the liquid" << Foam::exit(Foam::FatalIOError);
        }
        const Foam::dictionary& coeffs = dict.subDict("virtualMassCoeffs");
        const Foam::scalar c = coeffs.get<Foam::scalar>("coefficient");
        if (c < 0 || c > 1)
        {
            FatalIOErrorInFunction(coeffs)
                << "virtualMassCoeffs.coefficient = " << c
                << " is out of range; allowed: [0, 1] (0.5: a sphere in an"
                << " unbounded liquid)" << Foam::exit(Foam::FatalIOError);
        }
        return c;
    }
}

Foam::forceModels::virtualMass::virtualMass
(
    const dictionary& dict,
    const fvMesh& mesh
)
:
    forceModel(dict, mesh),
    coefficient_(addedMassCoefficient(dict))
{}


void Foam::forceModels::virtualMass::correct
(
    const volVectorField& U,
    const volScalarField& p
)
{
    const scalar t = U.time().value();
    tmp<volVectorField> tDUDt(U & fvc::grad(U));
    if (Uprev_.valid() && t > tPrev_)
    {
        tDUDt.ref() +=
            (U - Uprev_())/dimensionedScalar("dt", dimTime, t - tPrev_);
        Uprev_() = U;
    }
    else if (!Uprev_.valid())
    {
        Uprev_.reset
        (
            new volVectorField
            (
                IOobject
                (
                    "virtualMass:Uprevious",
                    U.time().timeName(),
                    U.mesh(),
                    IOobject::NO_READ,
                    IOobject::NO_WRITE,
                    false
                ),
                U
            )
        );
    }
    tPrev_ = t;
    DUDt_.reset(std::move(tDUDt), interpolate_);
}
