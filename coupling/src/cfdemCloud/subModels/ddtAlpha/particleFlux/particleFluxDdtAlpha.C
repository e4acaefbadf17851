#include "particleFluxDdtAlpha.H"
#include "addToRunTimeSelectionTable.H"
#include "fixedValueFvPatchFields.H"
#include "zeroGradientFvPatchFields.H"
#include "wallFvPatch.H"

namespace Foam
{
namespace ddtAlphaModels
{
    defineTypeNameAndDebug(particleFlux, 0);
    addToRunTimeSelectionTable(ddtAlphaModel, particleFlux, dictionary);
}
}

namespace
{
    //- The particle volume flux does not cross walls; it leaves with the
    //  particles through the other patches
    Foam::wordList particleFluxPatchTypes(const Foam::fvMesh& mesh)
    {
        Foam::wordList types
        (
            mesh.boundary().size(),
            Foam::zeroGradientFvPatchVectorField::typeName
        );
        forAll(mesh.boundary(), patchi)
        {
            const Foam::fvPatch& patch = mesh.boundary()[patchi];
            if (Foam::isA<Foam::wallFvPatch>(patch))
            {
                types[patchi] = Foam::fixedValueFvPatchVectorField::typeName;
            }
            else if (Foam::polyPatch::constraintType(patch.patch().type()))
            {
                types[patchi] = patch.patch().type();
            }
        }
        return types;
    }
}


Foam::ddtAlphaModels::particleFlux::particleFlux(const fvMesh& mesh)
:
    ddtAlphaModel(mesh),
    Js_
    (
        IOobject("particleVolumeFlux", mesh.time().timeName(), mesh,
                 IOobject::NO_READ, IOobject::NO_WRITE),
        mesh,
        dimensionedVector(dimVelocity, Zero),
        particleFluxPatchTypes(mesh)
    )
{}


void Foam::ddtAlphaModels::particleFlux::correct
(
    volScalarField& ddtAlpha,
    const volScalarField& alpha,
    const vectorField& VUcell,
    bool first
)
{
    Js_.primitiveFieldRef() = VUcell/mesh_.V();
    Js_.correctBoundaryConditions();
    surfaceScalarField phiJ(linearInterpolate(Js_) & mesh_.Sf());
    for (fvsPatchScalarField& pf : phiJ.boundaryFieldRef())
    {
        if (!pf.coupled())
        {
            pf = max(pf, scalar(0));
        }
    }
    ddtAlpha = fvc::div(phiJ);
}
