#include "momentumCouplingModel.H"
#include "FlatOutput.H"

namespace Foam
{
    defineTypeNameAndDebug(momentumCouplingModel, 0);
    defineRunTimeSelectionTable(momentumCouplingModel, dictionary);
}

Foam::momentumCouplingModel::momentumCouplingModel(const fvMesh& mesh, scalar rhoF)
:
    mesh_(mesh),
    rhoF_(rhoF)
{}


Foam::autoPtr<Foam::momentumCouplingModel> Foam::momentumCouplingModel::New
(
    const dictionary& dict,
    const fvMesh& mesh,
    scalar rhoF
)
{
    const word name(dict.getOrDefault<word>("momentumCoupling", "implicit"));
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(name);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "couplingProperties: unknown momentumCoupling " << name
            << "; allowed: "
            << flatOutput(dictionaryConstructorTablePtr_->sortedToc())
            << exit(FatalIOError);
    }
    return autoPtr<momentumCouplingModel>(cstrIter()(mesh, rhoF));
}
