/*---------------------------------------------------------------------------*\
    CFD-DEM erosion toolkit -- coupling library

Class
    Foam::voidFractionModels::diffused

Description
    The particle volume (and volume flux) deposited by another model, spread
    over a fixed physical width by diffusion, so that the void fraction and
    the drag's voidage factor no longer depend on the cell size once the
    cells are smaller than that width (Sun & Xiao 2015, J. Comput. Phys. 299,
    diffusion-based coarse graining).

    The particle volume fraction alpha_p = V_c/V of the deposit is the
    initial value of d(alpha_p)/dtau = D lap(alpha_p) over a pseudo-time tau
    with D tau = b^2/4: from a point deposit in free space this gives the
    Gaussian kernel exp(-r^2/b^2)/(pi^(3/2) b^3) of bandwidth b. It is
    integrated with nSteps implicit Euler steps (nSteps >= 2: one implicit
    step gives the kernel exp(-r/l)/r, whose value at the particle depends
    on the cell size again). Walls and open patches are zero-gradient (no
    volume leaves), so a deposit next to a wall is reflected by it. The
    result is clipped at zero and rescaled to the deposited volume, which
    therefore stays conserved to round-off; the volume flux is spread the
    same way. In parallel the diffusion crosses the processor patches.

    constant/couplingProperties:
    \verbatim
        voidFractionModel  diffused;
        diffusedCoeffs
        {
            depositModel   divided;  // centre | divided: the deposit
            bandwidth      1.95e-3;  // b (m): 3 particle diameters
            nSteps         4;        // implicit pseudo-time steps
            solver { solver PCG; preconditioner DIC; tolerance 1e-12; relTol 0; }
        }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef voidFractionModels_diffused_H
#define voidFractionModels_diffused_H

#include "voidFractionModel.H"

namespace Foam
{
namespace voidFractionModels
{

class diffused
:
    public voidFractionModel
{
    // Private data

        //- The model that deposits the volume before it is spread
        autoPtr<voidFractionModel> deposit_;

        //- Bandwidth b [m]: D tau = b^2/4
        scalar bandwidth_;

        label nSteps_;

        dictionary solverDict_;

    // Private Member Functions

        //- Spread a per-cell field (volume or volume flux per cell)
        //  (name: the temporary field's, distinct per quantity, since the
        //  mesh records each solve's performance under its field's name)
        template<class Type>
        void spread(Field<Type>& perCell, const word& name) const;

public:

    TypeName("diffused");

    diffused(const dictionary& dict, const fvMesh& mesh);

    virtual ~diffused() = default;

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
