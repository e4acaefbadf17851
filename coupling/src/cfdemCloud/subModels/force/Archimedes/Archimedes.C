#include "Archimedes.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace forceModels
{
    defineTypeNameAndDebug(Archimedes, 0);
    addToRunTimeSelectionTable(forceModel, Archimedes, dictionary);
}
}

Foam::forceModels::Archimedes::Archimedes(const dictionary& dict, const fvMesh& mesh)
:
    forceModel(dict, mesh),
    g_(dict.getOrDefault<vector>("g", vector(0, 0, -9.81)))
{}
