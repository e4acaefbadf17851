#include "diffusedVoidFraction.H"
#include "addToRunTimeSelectionTable.H"
#include "fvm.H"
#include "zeroGradientFvPatchFields.H"

namespace Foam
{
namespace voidFractionModels
{
    defineTypeNameAndDebug(diffused, 0);
    addToRunTimeSelectionTable(voidFractionModel, diffused, dictionary);
}
}

namespace
{
    Foam::dictionary defaultSolver()
    {
        Foam::dictionary d;
        d.add("solver", Foam::word("PCG"));
        d.add("preconditioner", Foam::word("DIC"));
        d.add("tolerance", 1e-12);
        d.add("relTol", 0.0);
        d.add("maxIter", 2000);
        return d;
    }
}

Foam::voidFractionModels::diffused::diffused
(
    const dictionary& dict,
    const fvMesh& mesh
)
:
    voidFractionModel(dict, mesh, typeName),
    deposit_(),
    bandwidth_(coeffs_.get<scalar>("bandwidth")),
    nSteps_(coeffs_.getOrDefault<label>("nSteps", 4)),
    solverDict_(coeffs_.subOrEmptyDict("solver"))
{
    const word depositType(coeffs_.getOrDefault<word>("depositModel", "divided"));
    if (depositType == typeName)
    {
        FatalIOErrorInFunction(dict)
            << "couplingProperties: diffusedCoeffs.depositModel " << depositType
            << " cannot deposit for itself; allowed: centre, divided"
            << exit(FatalIOError);
    }
    if (!(bandwidth_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "couplingProperties: diffusedCoeffs.bandwidth " << bandwidth_
            << " out of range; allowed: > 0 (m)" << exit(FatalIOError);
    }
    if (nSteps_ < 2 || nSteps_ > 100)
    {
        FatalIOErrorInFunction(dict)
            << "couplingProperties: diffusedCoeffs.nSteps " << nSteps_
            << " out of range; allowed: 2 to 100" << exit(FatalIOError);
    }
    if (solverDict_.empty())
    {
        solverDict_ = defaultSolver();
    }

    dictionary depositDict(dict);
    depositDict.set("voidFractionModel", depositType);
    deposit_ = voidFractionModel::New(depositDict, mesh);

    Info<< "    spread by diffusion over the bandwidth " << bandwidth_
        << " m (" << nSteps_ << " implicit steps), deposit: " << depositType
        << endl;
}


template<class Type>
void Foam::voidFractionModels::diffused::spread
(
    Field<Type>& perCell,
    const word& name
) const
{
    typedef GeometricField<Type, fvPatchField, volMesh> fieldType;

    const scalarField& V = mesh_.V();
    if (gMax(mag(perCell)) <= 0)
    {
        return;
    }

    fieldType f
    (
        IOobject
        (
            name,
            mesh_.time().timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh_,
        dimensioned<Type>(dimless, Zero),
        zeroGradientFvPatchField<Type>::typeName
    );
    f.primitiveFieldRef() = perCell/V;
    f.correctBoundaryConditions();

    const dimensionedScalar DdTau
    (
        "DdTau",
        dimArea,
        sqr(bandwidth_)/(4*nSteps_)
    );
    // the solver's residual line every step would swamp the run's log
    const int printed = SolverPerformance<Type>::debug;
    SolverPerformance<Type>::debug = 0;
    for (label step = 0; step < nSteps_; ++step)
    {
        const fieldType f0("f0", f);
        fvMatrix<Type> eqn
        (
            fvm::Sp(dimensionedScalar("one", dimless, 1.0), f)
          - fvm::laplacian(DdTau, f, "laplacian(" + name + ")")
         ==
            f0
        );
        eqn.solve(solverDict_);
    }
    SolverPerformance<Type>::debug = printed;

    perCell = f.primitiveField()*V;
}


void Foam::voidFractionModels::diffused::particleVolume
(
    const List<point>& x,
    const List<vector>& v,
    const scalarField& r,
    const labelList& cells,
    const boolList& owned,
    const cellLocator& search,
    scalarField& Vcell,
    vectorField& volumeFlux
) const
{
    deposit_->particleVolume
    (
        x, v, r, cells, owned, search, Vcell, volumeFlux
    );

    const scalar deposited = gSum(Vcell);
    if (deposited <= 0)
    {
        return;
    }
    spread(Vcell, "voidFractionSpreadVolume");
    Vcell = max(Vcell, scalar(0));
    Vcell *= deposited/gSum(Vcell);

    if (volumeFlux.size())
    {
        spread(volumeFlux, "voidFractionSpreadFlux");
    }
}
