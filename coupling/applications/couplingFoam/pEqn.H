// Pressure, Model A: U = HbyA - rAU alpha grad(p) and
// d(alpha)/dt + div(alpha_f phi) = 0, with d(alpha)/dt the cloud's
// continuity source (couplingProperties ddtAlpha)
volScalarField rAU(1.0/UEqn.A());
volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));

surfaceScalarField phiHbyA
(
    "phiHbyA",
    fvc::flux(HbyA) + fvc::interpolate(alphaL*rAU)*fvc::ddtCorr(U, phi)
);

if (p.needReference())
{
    adjustPhi(phiHbyA, U, p);
}

surfaceScalarField alphaRAUf("alphaRAUf", alphaf*fvc::interpolate(alphaL*rAU));

while (pimple.correctNonOrthogonal())
{
    fvScalarMatrix pEqn
    (
        fvm::laplacian(alphaRAUf, p)
     ==
        particles.ddtAlpha() + fvc::div(alphaf*phiHbyA)
    );

    pEqn.setReference(pRefCell, pRefValue);

    pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

    if (pimple.finalNonOrthogonalIter())
    {
        phi = phiHbyA - pEqn.flux()/alphaf;
        alphaPhi = alphaf*phi;
    }
}

#include "continuityErrs.H"

p.relax();

U = HbyA - rAU*alphaL*fvc::grad(p);
U.correctBoundaryConditions();
fvOptions.correct(U);
