/*---------------------------------------------------------------------------*\
    CFD-DEM erosion toolkit -- coupling library

Class
    Foam::voidFractionModels::centre

Description
    Each particle's whole volume goes to the cell that holds its centre.
    Cheap; the void fraction jumps when a particle crosses a face.

\*---------------------------------------------------------------------------*/

#ifndef voidFractionModels_centre_H
#define voidFractionModels_centre_H

#include "voidFractionModel.H"

namespace Foam
{
namespace voidFractionModels
{

class centre
:
    public voidFractionModel
{
public:

    TypeName("centre");

    centre(const dictionary& dict, const fvMesh& mesh);

    virtual ~centre() = default;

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
