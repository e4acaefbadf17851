#include "centreVoidFraction.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace voidFractionModels
{
    defineTypeNameAndDebug(centre, 0);
    addToRunTimeSelectionTable(voidFractionModel, centre, dictionary);
}
}

Foam::voidFractionModels::centre::centre
(
    const dictionary& dict,
    const fvMesh& mesh
)
:
    voidFractionModel(dict, mesh, typeName)
{}

void Foam::voidFractionModels::centre::particleVolume
(
    const List<point>& x,
    const List<vector>& v,
    const scalarField& r,
    const labelList& cells,
    const boolList& owned,
    const cellLocator&,
    scalarField& Vcell,
    vectorField& volumeFlux
) const
{
    Vcell = 0;
    volumeFlux = Zero;
    const bool flux = volumeFlux.size() > 0;
    forAll(x, i)
    {
        if (owned[i] && cells[i] >= 0)
        {
            const scalar Vp = sphereVolume(r[i]);
            Vcell[cells[i]] += Vp;
            if (flux)
            {
                volumeFlux[cells[i]] += Vp*v[i];
            }
        }
    }
}
