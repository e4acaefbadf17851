/*---------------------------------------------------------------------------*\
    CFD-DEM erosion toolkit -- coupling library

Class
    Foam::voidFractionModel

Description
    Run-time selectable distribution of the particles' volume over the cells,
    giving the liquid volume fraction (void fraction)
        alpha = max(1 - sum_p V_p,c / V_c, alphaMin)
    and, with the same shares, the particles' volume flux per cell
        J_s = sum_p V_p,c v_p / V_c    (alpha_p u_p of the particle phase)
    from which the continuity source d(alpha)/dt = div(J_s) is formed.

    constant/couplingProperties:
    \verbatim
        voidFractionModel  divided;       // centre | divided
        alphaMin           0.2;           // lower clip
    \endverbatim

    Parallel: every rank sees the full particle arrays; each rank deposits the
    volume that falls into its own cells, and the volume found on no rank
    (near walls) goes to the cell of the particle's owner, so that the sum
    over all cells equals the particles' volume.

\*---------------------------------------------------------------------------*/

#ifndef voidFractionModel_H
#define voidFractionModel_H

#include "fvMesh.H"
#include "volFields.H"
#include "cellLocator.H"
#include "runTimeSelectionTables.H"

namespace Foam
{

class voidFractionModel
{
protected:

        const fvMesh& mesh_;
        dictionary coeffs_;
        scalar alphaMin_;

        //- Particle volume that could not be deposited locally is handed to
        //  the owner rank's cell (see class description), with its share of
        //  the volume flux
        void depositRemainder
        (
            const scalarField& Vp,
            const List<vector>& v,
            scalarField& depositedHere,
            const labelList& cells,
            const boolList& owned,
            scalarField& particleVolume,
            vectorField& volumeFlux
        ) const;

public:

    TypeName("voidFractionModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        voidFractionModel,
        dictionary,
        (const dictionary& dict, const fvMesh& mesh),
        (dict, mesh)
    );

        voidFractionModel
        (
            const dictionary& dict,
            const fvMesh& mesh,
            const word& type
        );

        static autoPtr<voidFractionModel> New
        (
            const dictionary& dict,
            const fvMesh& mesh
        );

    virtual ~voidFractionModel() = default;

    // Member Functions

        scalar alphaMin() const
        {
            return alphaMin_;
        }

        //- Volume of a particle of radius r
        static scalar sphereVolume(const scalar r);

        //- Whether the cube of half-width reach around x meets this rank's
        //  mesh (the particles a rank has to deposit for)
        bool reachesMesh(const point& x, const scalar reach) const;

        //- Particle volume [m3] and volume flux [m4/s] per cell from all
        //  particles: Vcell = sum_p V_p,c, volumeFlux = sum_p V_p,c v_p
        //  (an empty volumeFlux: the flux is not wanted)
        //  x, v, r: global arrays; cells: the local cell of each particle (-1
        //  if not on this rank); owned: this rank owns the particle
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
        ) const = 0;

        //- Void fraction field from the particle volume per cell (clipped)
        void voidFraction(const scalarField& Vcell, volScalarField& alpha) const;
};

} // End namespace Foam

#endif
