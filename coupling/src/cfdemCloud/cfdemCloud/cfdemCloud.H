/*---------------------------------------------------------------------------*\
    CFD-DEM erosion toolkit -- coupling library

Class
    Foam::cfdemCloud

Description
    The coupled particles seen from the liquid, in the way of CFDEMcoupling's
    cfdemCloud: every coupling interval (one CFD time step = N DEM steps)
        1. run the DEM for N steps                          (dataExchange)
        2. gather position, velocity, radius by id          (dataExchange)
        3. locate each particle's cell (octree, previous cell as hint); in
           parallel each particle is owned by exactly one rank
        4. particle volume per cell -> void fraction        (voidFractionModel)
        5. liquid velocity (interpolated) and local viscosity at the particle;
           the forces of the list forceModels (forceModel): the implicit
           coefficient K (drag, by its dragModel law) and the explicit force
           (Archimedes, pressureGradient)
        6. send K, u_f and the explicit force to the DEM    (dataExchange)
        7. liquid momentum source, equal and opposite to the drag:
              S = sum_p K_p (v_p - u_f,p) / V_c
           split into an implicit part Ksl (Us - U) and an explicit
           correction for interpolating u_f (exact balance at evaluation).
        8. two-way: the continuity source d(alpha)/dt of Model A (Eq. 28)

    d(alpha)/dt (ddtAlpha):
        particleFlux    from the particle phase's continuity, d(alpha)/dt =
                        -d(alpha_p)/dt = div(alpha_p u_p), with the particle
                        volume flux J_s = alpha_p u_p deposited with the void
                        fraction's own shares (J_s = 0 on walls, outflow only
                        through the other patches). It varies as smoothly as
                        the particles move (the default). It does not see
                        particles inserted or deleted inside the domain, nor
                        the alphaMin clip: timeDerivative does.
        timeDerivative  (alpha^n+1 - alpha^n)/dt of the deposited void
                        fraction: it jumps whenever a particle's volume (or a
                        share of it) moves to the next cell, and the liquid's
                        pressure has to answer a new source pattern every
                        step (1.8 x the pressure iterations in the
                        contraction benchmark); zero in the first step and
                        in the first step after a resume.
        Both conserve the liquid volume (sum over the cells is zero with the
        particles away from open patches); the first moment is -sum_p V_p v_p,
        for particleFlux every step on a uniform mesh away from boundaries
        (close to it elsewhere), otherwise on average over many cell changes.

    constant/couplingProperties:
    \verbatim
        couplingMode      twoWay;      // twoWay | oneWay | frozenFlow
        dataExchangeModel twoWayMPI;
        voidFractionModel divided;
        forceModels       (drag Archimedes); // drag | Archimedes | pressureGradient
        dragModel         DallaValle;   // the drag force's law
        alphaMin          0.2;
        ddtAlpha          particleFlux; // particleFlux | timeDerivative
        interpolation     true;        // cellPoint interpolation of the liquid at the particle (U, grad p, Du/Dt)
        rhoFluid          1020;        // liquid density [kg/m3]
        g                 (0 0 -9.81);
        rayleighCheck     { youngsModulus 5e6; poissonsRatio 0.25; density 1850; maxFraction 0.3; }
        diagnostics       true;        // postProcessing/coupling/couplingDiagnostics.dat
    \endverbatim

SourceFiles
    cfdemCloud.C

\*---------------------------------------------------------------------------*/

#ifndef cfdemCloud_H
#define cfdemCloud_H

#include "fvCFD.H"
#include "IOdictionary.H"
#include "Enum.H"
#include "cellLocator.H"
#include "OFstream.H"
#include "interpolationCellPoint.H"

#include "dataExchange.H"
#include "voidFractionModel.H"
#include "forceModel.H"
#include "ddtAlphaModel.H"
#include "momentumCouplingModel.H"
#include "couplingDiagnostics.H"
#include "couplingRestart.H"

namespace Foam
{

class cfdemCloud
{
public:

    enum class couplingMode { twoWay, oneWay, frozenFlow };

    static const Enum<couplingMode> couplingModeNames;

    //- How the continuity source d(alpha)/dt is formed (see above)


private:

        const fvMesh& mesh_;

        IOdictionary properties_;

        couplingMode mode_;
        //- The form of the continuity source d(alpha)/dt
        autoPtr<ddtAlphaModel> ddtAlpha_;

        scalar rhoF_;
        bool interpolate_;

        autoPtr<dataExchange> exchange_;
        autoPtr<voidFractionModel> voidFraction_;
        //- The forces on the particles, in couplingProperties' order
        PtrList<forceModel> forces_;

        cellLocator search_;

        //- DEM steps per coupling interval
        label nDemSteps_;

        // Per-particle arrays (global, row = id - 1)
        List<point> x_;
        List<vector> v_;
        scalarField r_;
        labelList cells_;
        boolList owned_;
        scalarField K_;
        List<vector> uf_;
        List<vector> fExplicit_;

        // Fields
        volScalarField alpha_;
        //- Continuity source d(alpha)/dt [1/s] (two-way)
        volScalarField ddtAlphaField_;
        //- The liquid's momentum source from the particles' drag
        autoPtr<momentumCouplingModel> momentum_;

        // Work space kept from step to step (no large allocation per step)
        scalarField Vcell_;
        vectorField VUcell_;
        //- u_f interpolation: kept while the liquid does not change (frozenFlow)
        autoPtr<interpolationCellPoint<vector>> UInterp_;
        //- Whether the force models hold the fields of the current liquid
        //  (in frozenFlow once for the run: the liquid does not change)
        bool forcesCorrected_ = false;

        // Diagnostics
        autoPtr<couplingDiagnostics> diagnostics_;
        couplingRestart restart_;
        scalar tCfd_, tDem_, tExchange_;
        label nLocated_, nTotal_;
        vector dragOnParticles_, sourceOnLiquid_;
        scalar driftRel_ = 0;
        scalar volumeInCells_ = 0;
        vector particleVolumeFlux_ = Zero;
        //- Mean void fraction the drag saw at the particles (their cells)
        scalar alphaAtParticles_ = 1;

        //- Resuming from a write: the forces the DEM held at that moment
        bool resume_ = false;
        //- The time name of that write (evolve() runs after the first time
        //  increment, so mesh_.time() has moved on by then)
        word resumeTime_;
        scalarField resumeK_;
        List<vector> resumeUf_, resumeF_;

        void readResumeForces();
        scalar volumeOfParticles_ = 0;
        bool started_ = false;

        void checkTimeSteps();
        void locate();
        void computeForces(const volVectorField& U, const volScalarField& p, const volScalarField& nu);
        void computeDdtAlpha(bool first);
        void writeDiagnostics(const volVectorField& U);

public:

        cfdemCloud(const volVectorField& U, const volScalarField& p);

        ~cfdemCloud();

    // Member Functions

        couplingMode mode() const { return mode_; }

        //- The liquid equations are solved (not frozen flow)
        bool solveLiquid() const { return mode_ != couplingMode::frozenFlow; }

        //- The particles act on the liquid (two-way)
        bool twoWay() const { return mode_ == couplingMode::twoWay; }

        //- The void fraction is computed: the liquid sees it (two-way) or
        //  the drag law has a voidage factor
        bool voidFractionUsed() const
        {
            bool uses = twoWay();
            for (const forceModel& f : forces_)
            {
                uses = uses || f.usesVoidFraction();
            }
            return uses;
        }

        const volScalarField& alpha() const { return alpha_; }

        //- Continuity source d(alpha)/dt of this step (zero unless two-way)
        const volScalarField& ddtAlpha() const { return ddtAlphaField_; }

        scalar rhoFluid() const { return rhoF_; }

        label nDemSteps() const { return nDemSteps_; }

        //- Advance the particles over one coupling interval and update the
        //  exchange fields (steps 1-7 above)
        void evolve
        (
            const volVectorField& U,
            const volScalarField& p,
            const volScalarField& nu
        );

        //- Kinematic momentum source on the liquid (zero unless two-way)
        tmp<fvVectorMatrix> momentumSource(volVectorField& U) const;

        //- Total drag on the particles and total source on the liquid [N]
        //  evaluated with the current U (after evolve: equal and opposite)
        vector totalDrag() const { return dragOnParticles_; }
        vector totalSource(const volVectorField& U) const;

        //- Add wall time spent in the liquid solution
        void addCfdTime(scalar seconds) { tCfd_ += seconds; }

        //- At write times: DEM restart file beside the liquid's time folder
        void write();

        //- Finish: flush event tables
        void finish();
};

} // End namespace Foam

#endif
