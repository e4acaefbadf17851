#include "timeDerivativeDdtAlpha.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace ddtAlphaModels
{
    defineTypeNameAndDebug(timeDerivative, 0);
    addToRunTimeSelectionTable(ddtAlphaModel, timeDerivative, dictionary);
}
}

Foam::ddtAlphaModels::timeDerivative::timeDerivative(const fvMesh& mesh)
:
    ddtAlphaModel(mesh)
{}


void Foam::ddtAlphaModels::timeDerivative::correct
(
    volScalarField& ddtAlpha,
    const volScalarField& alpha,
    const vectorField& VUcell,
    bool first
)
{
    scalarField& ddt = ddtAlpha.primitiveFieldRef();
    if (first || alphaPrev_.size() != ddt.size())
    {
        ddt = 0;
    }
    else
    {
        ddt = (alpha.primitiveField() - alphaPrev_)/mesh_.time().deltaTValue();
    }
    alphaPrev_ = alpha.primitiveField();
    ddtAlpha.correctBoundaryConditions();
}
