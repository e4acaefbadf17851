#include "gaussianVoidFraction.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace voidFractionModels
{
    defineTypeNameAndDebug(gaussian, 0);
    addToRunTimeSelectionTable(voidFractionModel, gaussian, dictionary);
}
}

Foam::voidFractionModels::gaussian::gaussian
(
    const dictionary& dict,
    const fvMesh& mesh
)
:
    voidFractionModel(dict, mesh, typeName),
    bandwidth_(coeffs_.get<scalar>("bandwidth")),
    cutoff_(coeffs_.getOrDefault<scalar>("cutoff", 2)),
    centres_(mesh.C().primitiveField())
{
    if (!(bandwidth_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "couplingProperties: gaussianCoeffs.bandwidth " << bandwidth_
            << " out of range; allowed: > 0 (m)" << exit(FatalIOError);
    }
    if (!(cutoff_ >= 1 && cutoff_ <= 5))
    {
        FatalIOErrorInFunction(dict)
            << "couplingProperties: gaussianCoeffs.cutoff " << cutoff_
            << " out of range; allowed: 1 to 5 (bandwidths)"
            << exit(FatalIOError);
    }

    const pointField& C = centres_;
    treeBoundBox bb(C);
    // a box a little larger than the centres (not exactly cubic: no point
    // on an octant boundary)
    bb.min() -= vector(1.1e-4, 1.3e-4, 1.7e-4)*max(bb.mag(), SMALL);
    bb.max() += vector(1.7e-4, 1.1e-4, 1.3e-4)*max(bb.mag(), SMALL);
    tree_.reset
    (
        new indexedOctree<treeDataPoint>
        (
            treeDataPoint(C),
            bb,
            10,     // max levels
            10.0,   // cells per leaf
            3.0     // duplicity
        )
    );
    Info<< "    Gaussian kernel of bandwidth " << bandwidth_
        << " m, truncated at " << cutoff_ << " bandwidths" << endl;
}


void Foam::voidFractionModels::gaussian::particleVolume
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
    Vcell = 0;
    volumeFlux = Zero;
    const bool flux = volumeFlux.size() > 0;
    const scalarField& V = mesh_.V();
    const pointField& C = centres_;
    const scalar reach = cutoff_*bandwidth_;
    const scalar b2 = sqr(bandwidth_);

    // pass 1: the kernel's cells on this rank and their weights; whether the
    // particle is located (on its owner) and its own cell is in the kernel
    labelListList kernelCells(x.size());
    List<scalarField> kernelWeights(x.size());
    scalarField weightSum(x.size(), Zero);
    // 0: located nowhere, 1: own cell beyond the cutoff, 2: resolved kernel
    scalarField kernelState(x.size(), Zero);
    forAll(x, i)
    {
        if (r[i] <= 0)
        {
            continue;
        }
        if (owned[i] && cells[i] >= 0)
        {
            kernelState[i] = 1;
        }
        if (!reachesMesh(x[i], reach))
        {
            continue;
        }
        kernelCells[i] = tree_->findSphere(x[i], sqr(reach));
        scalarField& w = kernelWeights[i];
        w.setSize(kernelCells[i].size());
        forAll(w, k)
        {
            const label c = kernelCells[i][k];
            w[k] = V[c]*exp(-magSqr(C[c] - x[i])/b2);
            weightSum[i] += w[k];
            if (owned[i] && c == cells[i])
            {
                kernelState[i] = 2;
            }
        }
    }
    Pstream::listCombineGather(weightSum, plusEqOp<scalar>());
    Pstream::listCombineScatter(weightSum);
    Pstream::listCombineGather(kernelState, plusEqOp<scalar>());
    Pstream::listCombineScatter(kernelState);

    // pass 2: deposit; a kernel that misses the own cell goes to the own cell
    forAll(x, i)
    {
        if (r[i] <= 0 || kernelState[i] < 0.5)
        {
            continue;
        }
        const scalar Vp = sphereVolume(r[i]);
        if (kernelState[i] > 1.5 && weightSum[i] > 0)
        {
            const scalar s = Vp/weightSum[i];
            forAll(kernelCells[i], k)
            {
                const label c = kernelCells[i][k];
                const scalar share = s*kernelWeights[i][k];
                Vcell[c] += share;
                if (flux)
                {
                    volumeFlux[c] += share*v[i];
                }
            }
        }
        else if (owned[i] && cells[i] >= 0)
        {
            Vcell[cells[i]] += Vp;
            if (flux)
            {
                volumeFlux[cells[i]] += Vp*v[i];
            }
        }
    }
}
