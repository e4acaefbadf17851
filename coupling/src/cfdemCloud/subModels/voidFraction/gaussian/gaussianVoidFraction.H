/*---------------------------------------------------------------------------*\
    CFD-DEM erosion toolkit -- coupling library

Class
    Foam::voidFractionModels::gaussian

Description
    Each particle's volume (and volume flux) spread over the cells around it
    with the Gaussian kernel w(r) = exp(-r^2/b^2) of a fixed physical
    bandwidth b, so that the void fraction, and the drag's voidage factor,
    no longer depend on the cell size once the cells are smaller than b.

    The kernel is evaluated at the centres of the cells within cutoff*b of
    the particle, weighted by their volumes, truncated there and normalised
    over the liquid cells found: near a wall the share the wall cuts off goes
    to the liquid side, and the particle's volume is conserved to round-off.
    A particle whose own cell's centre lies beyond the cutoff (cells much
    larger than b) deposits into its own cell instead, where the kernel
    would have put most of it; a particle located on no rank (outside the
    mesh) deposits nothing, as in the other models.

    Parallel: every rank sees the full particle arrays and weighs its own
    cells; the weights are summed over the ranks before the deposit, so a
    kernel that straddles a processor boundary is spread as in serial.

    The cost is one octree sphere search and the cells of the kernel per
    particle and step, independent of the mesh size.

    constant/couplingProperties:
    \verbatim
        voidFractionModel  gaussian;
        gaussianCoeffs
        {
            bandwidth   1.95e-3;   // b (m): 3 particle diameters
            cutoff      2;         // kernel truncated at cutoff*b
        }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef voidFractionModels_gaussian_H
#define voidFractionModels_gaussian_H

#include "voidFractionModel.H"
#include "indexedOctree.H"
#include "treeDataPoint.H"

namespace Foam
{
namespace voidFractionModels
{

class gaussian
:
    public voidFractionModel
{
    // Private data

        scalar bandwidth_;

        scalar cutoff_;

        //- The cell centres (the octree refers to them) and their octree
        const pointField centres_;
        autoPtr<indexedOctree<treeDataPoint>> tree_;

public:

    TypeName("gaussian");

    gaussian(const dictionary& dict, const fvMesh& mesh);

    virtual ~gaussian() = default;

    virtual void particleVolume
    (
        const List<point>& x,
        const List<vector>& v,
        const scalarField& r,
        const labelList& cells,
        const boolList& owned,
        const cellLocator& search,
        scalarField& Vcell,
        vectorField& volumeFlux
    ) const;
};

} // End namespace voidFractionModels
} // End namespace Foam

#endif
