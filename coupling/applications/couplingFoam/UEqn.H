// Momentum, Model A: alpha-weighted transport and stress, implicit drag source.
// The Sp term takes out alpha's own discrete rate of change (of the time and
// convection terms), leaving alpha^n dU/dt + alpha phi . grad U whichever form
// of d(alpha)/dt the continuity equation uses.
tmp<volScalarField> tnuEff(turbulence->nuEff());

fvVectorMatrix UEqn
(
    fvm::ddt(alphaL, U)
  + fvm::div(alphaPhi, U)
  - fvm::Sp(fvc::ddt(alphaL) + fvc::div(alphaPhi), U)
  - fvm::laplacian(alphaL*tnuEff(), U)
  - fvc::div(alphaL*tnuEff()*dev2(T(fvc::grad(U))))
 ==
    particles.momentumSource(U)
  + fvOptions(U)
);

UEqn.relax();

fvOptions.constrain(UEqn);

if (pimple.momentumPredictor())
{
    solve(UEqn == -alphaL*fvc::grad(p));

    fvOptions.correct(U);
}
