#include "pressureGradient.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace forceModels
{
    defineTypeNameAndDebug(pressureGradient, 0);
    addToRunTimeSelectionTable(forceModel, pressureGradient, dictionary);
}
}

Foam::forceModels::pressureGradient::pressureGradient
(
    const dictionary& dict,
    const fvMesh& mesh
)
:
    forceModel(dict, mesh)
{}
