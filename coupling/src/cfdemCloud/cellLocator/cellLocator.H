/*---------------------------------------------------------------------------*\
    cfdemCloud: the CFD side of the CFD-DEM erosion toolkit (OpenFOAM v1912)

Class
    Foam::cellLocator

Description
    Finds the cell that holds a point: a walk from a hint cell (the cell of
    the particle at the previous coupling step, or of the particle for its
    void-fraction satellites), an octree search without a hint or when the
    walk ends at the boundary.

    The inside test is chosen in couplingProperties:

        cellSearch  auto;   // auto | facePlanes | cellTets

    facePlanes tests the point against the plane of every face of the cell
    (a handful of dot products); it is exact, and consistent between the two
    cells of a face, when the faces are planar and the cells convex, as in
    the toolkit's gmsh hexahedral meshes. cellTets decomposes the cell into
    tetrahedra (OpenFOAM's default, any polyhedral mesh) at several times
    the cost. auto checks the mesh once (all faces planar and every cell
    convex within 1e-8 of its size) and takes facePlanes if it is, cellTets
    otherwise.

    The octree caches the cells' bounding boxes: building it on the medium
    contraction mesh (199,200 cells) then takes a fraction of meshSearch's
    uncached build.

SourceFiles
    cellLocator.C

\*---------------------------------------------------------------------------*/

#ifndef cellLocator_H
#define cellLocator_H

#include "polyMesh.H"
#include "dictionary.H"
#include "indexedOctree.H"
#include "treeDataCell.H"

namespace Foam
{

class cellLocator
{
    // Private data

        const polyMesh& mesh_;

        //- The inside test
        polyMesh::cellDecomposition decomposition_;

        //- Octree of the cells, built on the first search without a hint
        mutable autoPtr<indexedOctree<treeDataCell>> tree_;


    // Private Member Functions

        //- The decomposition named in dict (auto: from the mesh check)
        static polyMesh::cellDecomposition select
        (
            const dictionary& dict,
            const polyMesh& mesh
        );

        //- Walk from seed towards p; -1 when the walk leaves the mesh
        label walk(const point& p, label seed) const;


public:

    //- Construct from the couplingProperties dictionary
    cellLocator(const dictionary& dict, const polyMesh& mesh);

    //- No copy
    cellLocator(const cellLocator&) = delete;
    void operator=(const cellLocator&) = delete;


    // Member Functions

        //- True if every face is planar and every cell convex within tol
        //  (relative to the face / cell size); collective in parallel
        static bool planarConvex(const polyMesh& mesh, scalar tol = 1e-8);

        //- The inside test in use
        polyMesh::cellDecomposition decomposition() const
        {
            return decomposition_;
        }

        //- Its name: facePlanes or cellTets
        word decompositionName() const;

        //- The cell holding p (-1 if none on this rank): a walk from the
        //  hint cell if hint >= 0, the octree without a hint or when the
        //  walk ends at the boundary
        label findCell(const point& p, label hint) const;
};

} // End namespace Foam

#endif
