#include "voidFractionModel.H"
#include "mathematicalConstants.H"
#include "FlatOutput.H"

namespace Foam
{
    defineTypeNameAndDebug(voidFractionModel, 0);
    defineRunTimeSelectionTable(voidFractionModel, dictionary);
}

Foam::voidFractionModel::voidFractionModel
(
    const dictionary& dict,
    const fvMesh& mesh,
    const word& type
)
:
    mesh_(mesh),
    coeffs_(dict.subOrEmptyDict(type + "Coeffs")),
    alphaMin_(dict.getOrDefault<scalar>("alphaMin", 0.2))
{
    if (alphaMin_ <= 0 || alphaMin_ >= 1)
    {
        FatalIOErrorInFunction(dict)
            << "couplingProperties: alphaMin " << alphaMin_
            << " out of range; allowed: 0 < alphaMin < 1"
            << exit(FatalIOError);
    }
}

Foam::autoPtr<Foam::voidFractionModel> Foam::voidFractionModel::New
(
    const dictionary& dict,
    const fvMesh& mesh
)
{
    const word modelType(dict.get<word>("voidFractionModel"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "couplingProperties: unknown voidFractionModel " << modelType
            << "; allowed: "
            << flatOutput(dictionaryConstructorTablePtr_->sortedToc())
            << exit(FatalIOError);
    }

    Info<< "Void fraction model: " << modelType << endl;
    return autoPtr<voidFractionModel>(cstrIter()(dict, mesh));
}

Foam::scalar Foam::voidFractionModel::sphereVolume(const scalar r)
{
    return 4.0/3.0*constant::mathematical::pi*pow3(r);
}

bool Foam::voidFractionModel::reachesMesh
(
    const point& x,
    const scalar reach
) const
{
    return mesh_.bounds().overlaps
    (
        boundBox(x - vector::one*reach, x + vector::one*reach)
    );
}

void Foam::voidFractionModel::depositRemainder
(
    const scalarField& Vp,
    const List<vector>& v,
    scalarField& depositedHere,
    const labelList& cells,
    const boolList& owned,
    scalarField& particleVolume,
    vectorField& volumeFlux
) const
{
    // total deposited over all ranks, per particle
    Pstream::listCombineGather(depositedHere, plusEqOp<scalar>());
    Pstream::listCombineScatter(depositedHere);

    forAll(Vp, i)
    {
        if (owned[i] && cells[i] >= 0)
        {
            const scalar rest = Vp[i] - depositedHere[i];
            particleVolume[cells[i]] += rest;
            if (volumeFlux.size())
            {
                volumeFlux[cells[i]] += rest*v[i];
            }
        }
    }
}

void Foam::voidFractionModel::voidFraction
(
    const scalarField& Vcell,
    volScalarField& alpha
) const
{
    const scalarField& V = mesh_.V();
    scalarField& a = alpha.primitiveFieldRef();
    forAll(a, celli)
    {
        a[celli] = max(1 - Vcell[celli]/V[celli], alphaMin_);
    }
    alpha.correctBoundaryConditions();
}
