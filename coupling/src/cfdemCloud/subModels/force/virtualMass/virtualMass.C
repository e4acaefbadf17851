#include "virtualMass.H"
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
