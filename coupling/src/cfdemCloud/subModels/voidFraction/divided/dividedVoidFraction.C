#include "dividedVoidFraction.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace voidFractionModels
{
    defineTypeNameAndDebug(divided, 0);
    addToRunTimeSelectionTable(voidFractionModel, divided, dictionary);
}
}

Foam::voidFractionModels::divided::divided
(
    const dictionary& dict,
    const fvMesh& mesh
)
:
    voidFractionModel(dict, mesh, typeName)
{
    const label nShells = coeffs_.getOrDefault<label>("nShells", 2);
    if (nShells < 1 || nShells > 10)
    {
        FatalIOErrorInFunction(dict)
            << "couplingProperties: dividedCoeffs.nShells " << nShells
            << " out of range; allowed: 1 to 10" << exit(FatalIOError);
    }

    List<vector> dirs(14);
    label k = 0;
    for (direction c = 0; c < 3; ++c)
    {
        vector e(Zero);
        e[c] = 1;
        dirs[k++] = e;
        dirs[k++] = -e;
    }
    for (const scalar sx : {-1.0, 1.0})
    {
        for (const scalar sy : {-1.0, 1.0})
        {
            for (const scalar sz : {-1.0, 1.0})
            {
                dirs[k++] = vector(sx, sy, sz)/sqrt(3.0);
            }
        }
    }

    offsets_.setSize(nShells*dirs.size());
    k = 0;
    for (label s = 0; s < nShells; ++s)
    {
        // shell s holds the volume fraction [s, s+1]/nShells; its point sits
        // at the radius that halves the shell's volume
        const scalar rs = cbrt((s + 0.5)/nShells);
        for (const vector& d : dirs)
        {
            offsets_[k++] = rs*d;
        }
    }
}

void Foam::voidFractionModels::divided::particleVolume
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
    const scalar share = 1.0/offsets_.size();

    scalarField Vp(x.size(), Zero);
    scalarField deposited(x.size(), Zero);

    forAll(x, i)
    {
        if (r[i] <= 0)
        {
            continue;
        }
        Vp[i] = sphereVolume(r[i]);
        if (!reachesMesh(x[i], r[i]))
        {
            continue;
        }

        const label hint = cells[i];
        for (const vector& off : offsets_)
        {
            const point sat = x[i] + r[i]*off;
            const label celli = search.findCell(sat, hint);
            if (celli >= 0)
            {
                Vcell[celli] += share*Vp[i];
                if (flux)
                {
                    volumeFlux[celli] += share*Vp[i]*v[i];
                }
                deposited[i] += share*Vp[i];
            }
        }
    }

    depositRemainder(Vp, v, deposited, cells, owned, Vcell, volumeFlux);
}
