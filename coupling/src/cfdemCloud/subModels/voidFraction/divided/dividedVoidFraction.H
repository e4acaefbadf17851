/*---------------------------------------------------------------------------*\
    CFD-DEM erosion toolkit -- coupling library

Class
    Foam::voidFractionModels::divided

Description
    Each particle's volume is divided into equal parts carried by satellite
    points inside the sphere: nShells shells of equal volume (the point of a
    shell at the radius that halves its volume) times 14 directions (the 6
    axes and the 8 cube diagonals). Every part goes to the cell holding its
    satellite point; parts outside the mesh go to the particle's own cell, so
    the particle volume summed over the cells is exact.

    \verbatim
        dividedCoeffs { nShells 2; }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef voidFractionModels_divided_H
#define voidFractionModels_divided_H

#include "voidFractionModel.H"

namespace Foam
{
namespace voidFractionModels
{

class divided
:
    public voidFractionModel
{
    //- Satellite offsets for a unit sphere
    List<vector> offsets_;

public:

    TypeName("divided");

    divided(const dictionary& dict, const fvMesh& mesh);

    virtual ~divided() = default;

    const List<vector>& offsets() const
    {
        return offsets_;
    }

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
