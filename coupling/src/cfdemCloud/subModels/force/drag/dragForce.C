#include "dragForce.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace forceModels
{
    defineTypeNameAndDebug(drag, 0);
    addToRunTimeSelectionTable(forceModel, drag, dictionary);
}
}

Foam::forceModels::drag::drag(const dictionary& dict, const fvMesh& mesh)
:
    forceModel(dict, mesh),
    law_(dragModel::New(dict))
{}
