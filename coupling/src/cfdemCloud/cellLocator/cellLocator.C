#include "cellLocator.H"

#include "treeBoundBox.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::polyMesh::cellDecomposition Foam::cellLocator::select
(
    const dictionary& dict,
    const polyMesh& mesh
)
{
    const word name(dict.getOrDefault<word>("cellSearch", "auto"));
    if (name == "facePlanes")
    {
        return polyMesh::FACE_PLANES;
    }
    if (name == "cellTets")
    {
        return polyMesh::CELL_TETS;
    }
    if (name != "auto")
    {
        FatalIOErrorInFunction(dict)
            << "couplingProperties: unknown cellSearch " << name
            << "; allowed: auto facePlanes cellTets" << exit(FatalIOError);
    }
    return planarConvex(mesh) ? polyMesh::FACE_PLANES : polyMesh::CELL_TETS;
}


Foam::label Foam::cellLocator::walk(const point& p, label seed) const
{
    // OpenFOAM's meshSearch::findCellWalk: from the seed, move to the
    // face neighbour nearest to p until a cell holds p
    const vectorField& C = mesh_.cellCentres();
    label cur = seed;
    if (mesh_.pointInCell(p, cur, decomposition_))
    {
        return cur;
    }
    scalar nearest = magSqr(C[cur] - p);
    while (true)
    {
        label next = -1;
        for (const label facei : mesh_.cells()[cur])
        {
            if (!mesh_.isInternalFace(facei))
            {
                continue;
            }
            label celli = mesh_.faceOwner()[facei];
            if (celli == cur)
            {
                celli = mesh_.faceNeighbour()[facei];
            }
            if (mesh_.pointInCell(p, celli, decomposition_))
            {
                return celli;
            }
            const scalar d = magSqr(C[celli] - p);
            if (d < nearest)
            {
                nearest = d;
                next = celli;
            }
        }
        if (next < 0)
        {
            return -1;
        }
        cur = next;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cellLocator::cellLocator(const dictionary& dict, const polyMesh& mesh)
:
    mesh_(mesh),
    decomposition_(select(dict, mesh))
{
    Info<< "cellLocator: inside test " << decompositionName() << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::cellLocator::planarConvex(const polyMesh& mesh, const scalar tol)
{
    const pointField& pts = mesh.points();
    const vectorField& Cf = mesh.faceCentres();
    const vectorField& Sf = mesh.faceAreas();
    const labelList& own = mesh.faceOwner();

    bool ok = true;
    forAll(mesh.faces(), facei)
    {
        const scalar a = mag(Sf[facei]);
        if (a <= 0)
        {
            ok = false;
            break;
        }
        const vector n(Sf[facei]/a);
        const scalar h = sqrt(a);
        for (const label pi : mesh.faces()[facei])
        {
            if (mag((pts[pi] - Cf[facei]) & n) > tol*h)
            {
                ok = false;
                break;
            }
        }
        if (!ok) break;
    }

    // convex: every point of a cell on the inner side of each of its faces
    for (label celli = 0; ok && celli < mesh.nCells(); ++celli)
    {
        const labelList cellPts(mesh.cellPoints()[celli]);
        for (const label facei : mesh.cells()[celli])
        {
            const scalar a = mag(Sf[facei]);
            const vector n((own[facei] == celli ? 1 : -1)*Sf[facei]/a);
            const scalar h = sqrt(a);
            for (const label pi : cellPts)
            {
                if (((pts[pi] - Cf[facei]) & n) > tol*h)
                {
                    ok = false;
                    break;
                }
            }
            if (!ok) break;
        }
    }

    reduce(ok, andOp<bool>());
    return ok;
}


Foam::word Foam::cellLocator::decompositionName() const
{
    return decomposition_ == polyMesh::FACE_PLANES ? "facePlanes" : "cellTets";
}


Foam::label Foam::cellLocator::findCell(const point& p, const label hint) const
{
    if (hint >= 0)
    {
        // a walk ends at a wall when the domain is not convex (around the
        // step of the contraction): the octree has the last word
        const label celli = walk(p, hint);
        if (celli >= 0)
        {
            return celli;
        }
    }
    if (!tree_.valid())
    {
        treeBoundBox bb(mesh_.points());
        bb.inflate(1e-6);
        tree_.reset
        (
            new indexedOctree<treeDataCell>
            (
                treeDataCell(true, mesh_, decomposition_),  // cached bounding boxes
                bb,
                8,      // max level
                10,     // leaf size
                6.0     // duplicity
            )
        );
    }
    return tree_->findInside(p);
}

// ************************************************************************* //
