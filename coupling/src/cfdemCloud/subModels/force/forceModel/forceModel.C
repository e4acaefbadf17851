#include "forceModel.H"
#include "FlatOutput.H"

namespace Foam
{
    defineTypeNameAndDebug(forceModel, 0);
    defineRunTimeSelectionTable(forceModel, dictionary);
}

bool Foam::interpolationSwitch(const dictionary& couplingProperties)
{
    return couplingProperties.getOrDefault<bool>("interpolation", true);
}


Foam::forceModel::forceModel(const dictionary& dict, const fvMesh& mesh)
:
    dict_(dict),
    mesh_(mesh),
    rhoF_(dict.get<scalar>("rhoFluid")),
    interpolate_(interpolationSwitch(dict))
{}


Foam::autoPtr<Foam::forceModel> Foam::forceModel::New
(
    const word& name,
    const dictionary& dict,
    const fvMesh& mesh
)
{
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(name);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "couplingProperties: unknown force model " << name
            << " in forceModels; allowed: "
            << flatOutput(dictionaryConstructorTablePtr_->sortedToc())
            << exit(FatalIOError);
    }
    return autoPtr<forceModel>(cstrIter()(dict, mesh));
}


Foam::PtrList<Foam::forceModel> Foam::forceModel::NewList
(
    const dictionary& dict,
    const fvMesh& mesh
)
{
    for (const word old : {"buoyancy", "pressureGradientForce"})
    {
        if (dict.found(old))
        {
            FatalIOErrorInFunction(dict)
                << "couplingProperties: " << old << " is replaced by the "
                << "list forceModels, e.g. forceModels (drag Archimedes "
                << "pressureGradient);" << exit(FatalIOError);
        }
    }
    const wordList names(dict.get<wordList>("forceModels"));
    if (names.empty())
    {
        FatalIOErrorInFunction(dict)
            << "couplingProperties: forceModels is empty; allowed: a list of "
            << flatOutput(dictionaryConstructorTablePtr_->sortedToc())
            << exit(FatalIOError);
    }
    PtrList<forceModel> models(names.size());
    wordList described(names.size());
    forAll(names, i)
    {
        for (label j = 0; j < i; ++j)
        {
            if (names[j] == names[i])
            {
                FatalIOErrorInFunction(dict)
                    << "couplingProperties: force model " << names[i]
                    << " listed twice in forceModels" << exit(FatalIOError);
            }
        }
        models.set(i, New(names[i], dict, mesh));
        described[i] = models[i].description();
    }
    Info<< "Forces on the particles: " << flatOutput(described) << endl;
    return models;
}
