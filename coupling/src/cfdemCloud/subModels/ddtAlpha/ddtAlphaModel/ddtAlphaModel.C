#include "ddtAlphaModel.H"
#include "FlatOutput.H"

namespace Foam
{
    defineTypeNameAndDebug(ddtAlphaModel, 0);
    defineRunTimeSelectionTable(ddtAlphaModel, dictionary);
}

Foam::ddtAlphaModel::ddtAlphaModel(const fvMesh& mesh)
:
    mesh_(mesh)
{}


Foam::autoPtr<Foam::ddtAlphaModel> Foam::ddtAlphaModel::New
(
    const dictionary& dict,
    const fvMesh& mesh
)
{
    const word name(dict.getOrDefault<word>("ddtAlpha", "particleFlux"));
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(name);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "couplingProperties: unknown ddtAlpha " << name << "; allowed: "
            << flatOutput(dictionaryConstructorTablePtr_->sortedToc())
            << exit(FatalIOError);
    }
    return autoPtr<ddtAlphaModel>(cstrIter()(mesh));
}
