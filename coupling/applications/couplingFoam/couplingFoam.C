/*---------------------------------------------------------------------------*\
    CFD-DEM erosion toolkit

Application
    couplingFoam

Description
    Transient incompressible liquid with LIGGGHTS particles embedded as a
    library (CFDEM style), volume-averaged equations "Model A" (Cheng et al.
    2018, Eq. 28-29; Zhou et al. 2010):

        d(alpha)/dt + div(alpha U) = 0
        d(alpha U)/dt + div(alpha U U) - div(alpha nuEff grad U)
            = - alpha grad(p) + S_p/rho

    with alpha the void fraction and S_p the particle-liquid momentum source
    (implicit drag, equal and opposite to the drag on the particles). The
    cloud (libcfdemCloud) runs the DEM every CFD step for N DEM steps and
    provides d(alpha)/dt of the continuity equation (couplingProperties
    ddtAlpha: particleFlux, div(alpha_p u_p) from the particles' volume flux,
    or timeDerivative).

    couplingMode (constant/couplingProperties):
        twoWay      the particles act on the liquid (alpha, S_p)
        oneWay      the liquid is solved without particles (alpha = 1, S_p = 0)
        frozenFlow  the liquid is not solved: U and p stay as read

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "turbulentTransportModel.H"
#include "pimpleControl.H"
#include "fvOptions.H"

#include "cfdemCloud.H"

#include <chrono>

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Transient incompressible liquid coupled with LIGGGHTS particles"
        " (volume-averaged Model A, implicit drag)."
    );

    #include "postProcess.H"
    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createControl.H"
    #include "createFields.H"
    #include "initContinuityErrs.H"

    turbulence->validate();

    Info<< "\nStarting time loop\n" << endl;

    bool firstStep = true;

    while (runTime.run())
    {
        ++runTime;
        Info<< "Time = " << runTime.timeName() << nl << endl;

        particles.evolve(U, p, laminarTransport.nu()());

        if (particles.solveLiquid())
        {
            const auto t0 = std::chrono::steady_clock::now();

            if (particles.twoWay())
            {
                alphaL = particles.alpha();
                if (firstStep)
                {
                    // the particles were there before the first step: no
                    // d(alpha)/dt from the initial alpha = 1
                    alphaL.oldTime() = alphaL;
                }
                alphaf = fvc::interpolate(alphaL);
            }

            while (pimple.loop())
            {
                #include "UEqn.H"

                while (pimple.correct())
                {
                    #include "pEqn.H"
                }

                if (pimple.turbCorr())
                {
                    laminarTransport.correct();
                    turbulence->correct();
                }
            }

            particles.addCfdTime
            (
                std::chrono::duration<double>
                (
                    std::chrono::steady_clock::now() - t0
                ).count()
            );
        }

        firstStep = false;

        runTime.write();
        particles.write();

        runTime.printExecutionTime(Info);
    }

    particles.finish();

    Info<< "End\n" << endl;

    return 0;
}
