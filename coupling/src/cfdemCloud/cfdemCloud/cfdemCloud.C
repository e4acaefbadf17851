#include "cfdemCloud.H"
#include "interpolationCellPoint.H"
#include "mathematicalConstants.H"
#include "fvm.H"
#include "fvc.H"
#include "linear.H"
#include "wallFvPatch.H"
#include "fixedValueFvPatchFields.H"
#include "zeroGradientFvPatchFields.H"

#include <chrono>
#include <limits>

#include "fileExchange.H"

// * * * * * * * * * * * * * * * * Static Data  * * * * * * * * * * * * * * //

const Foam::Enum<Foam::cfdemCloud::couplingMode>
Foam::cfdemCloud::couplingModeNames
({
    { couplingMode::twoWay, "twoWay" },
    { couplingMode::oneWay, "oneWay" },
    { couplingMode::frozenFlow, "frozenFlow" },
});

namespace
{
    using wallClock = std::chrono::steady_clock;

    double seconds(wallClock::time_point a, wallClock::time_point b)
    {
        return std::chrono::duration<double>(b - a).count();
    }

    //- A couplingProperties entry naming one of an Enum's words (default:
    //  the entry is optional); an unknown word stops with the allowed ones
    template<class EnumType>
    EnumType readChoice
    (
        const Foam::dictionary& dict,
        const Foam::word& key,
        const Foam::Enum<EnumType>& names,
        const Foam::word& defaultName = Foam::word::null
    )
    {
        const Foam::word name
        (
            defaultName.empty()
          ? dict.get<Foam::word>(key)
          : dict.getOrDefault<Foam::word>(key, defaultName)
        );
        if (!names.found(name))
        {
            FatalIOErrorInFunction(dict)
                << "couplingProperties: unknown " << key << ' ' << name
                << "; allowed: " << Foam::flatOutput(names.sortedToc())
                << Foam::exit(Foam::FatalIOError);
        }
        return names[name];
    }
}


// * * * * * * * * * * * * * * * * Constructor  * * * * * * * * * * * * * * //

Foam::cfdemCloud::cfdemCloud(const volVectorField& U, const volScalarField& p)
:
    mesh_(U.mesh()),
    properties_
    (
        IOobject
        (
            "couplingProperties",
            mesh_.time().constant(),
            mesh_,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    mode_(readChoice(properties_, "couplingMode", couplingModeNames)),
    ddtAlpha_(ddtAlphaModel::New(properties_, mesh_)),
    rhoF_(properties_.get<scalar>("rhoFluid")),
    interpolate_(interpolationSwitch(properties_)),
    exchange_(nullptr),
    voidFraction_(voidFractionModel::New(properties_, mesh_)),
    forces_(forceModel::NewList(properties_, mesh_)),
    search_(properties_, mesh_),
    nDemSteps_(0),
    alpha_
    (
        IOobject("voidfraction", mesh_.time().timeName(), mesh_,
                 IOobject::NO_READ, IOobject::AUTO_WRITE),
        mesh_,
        dimensionedScalar("one", dimless, 1.0)
    ),
    ddtAlphaField_
    (
        IOobject("ddtAlpha", mesh_.time().timeName(), mesh_,
                 IOobject::NO_READ, IOobject::NO_WRITE),
        mesh_,
        dimensionedScalar(dimless/dimTime, Zero)
    ),
    momentum_(momentumCouplingModel::New(properties_, mesh_, rhoF_)),
    restart_(mesh_.time()),
    tCfd_(0),
    tDem_(0),
    tExchange_(0),
    nLocated_(0),
    nTotal_(0),
    dragOnParticles_(Zero),
    sourceOnLiquid_(Zero)
{
    if (rhoF_ <= 0)
    {
        FatalIOErrorInFunction(properties_)
            << "couplingProperties: rhoFluid " << rhoF_
            << " out of range; allowed: > 0" << exit(FatalIOError);
    }

    // the DEM last: everything that can be checked without it comes first
    exchange_ = dataExchange::New(properties_, mesh_);
    checkTimeSteps();
    readResumeForces();

    diagnostics_.reset
    (
        new couplingDiagnostics
        (
            mesh_.time(), properties_.getOrDefault<bool>("diagnostics", true)
        )
    );

    Info<< "Coupling: " << couplingModeNames[mode_] << ", "
        << nDemSteps_ << " DEM steps of " << exchange_->demDt()
        << " s per CFD step of " << mesh_.time().deltaTValue() << " s";
    if (twoWay())
    {
        Info<< ", d(alpha)/dt: " << ddtAlpha_->type();
    }
    if (!voidFractionUsed())
    {
        Info<< nl << "Void fraction: not computed (alpha = 1): the liquid is "
            << "not coupled back and no force model reads it";
    }
    Info<< nl << endl;
}


Foam::cfdemCloud::~cfdemCloud()
{}


// * * * * * * * * * * * * * * Private Functions * * * * * * * * * * * * * * //

void Foam::cfdemCloud::checkTimeSteps()
{
    const scalar dtCfd = mesh_.time().deltaTValue();
    const scalar dtDem = exchange_->demDt();
    const scalar ratio = dtCfd/dtDem;
    const label n = label(std::round(ratio));

    if (n < 1 || mag(ratio - n) > 1e-6*ratio)
    {
        FatalErrorInFunction
            << "controlDict deltaT " << dtCfd
            << " is not an integer multiple of the DEM time step " << dtDem
            << " (ratio " << ratio << "); allowed: deltaT = N x DEM dt, N >= 1"
            << exit(FatalError);
    }
    nDemSteps_ = n;

    if (properties_.found("rayleighCheck"))
    {
        const dictionary& rc = properties_.subDict("rayleighCheck");
        const scalar E = rc.get<scalar>("youngsModulus");
        const scalar nu = rc.get<scalar>("poissonsRatio");
        const scalar rho = rc.get<scalar>("density");
        const scalar d = rc.get<scalar>("diameter");
        const scalar maxFraction = rc.get<scalar>("maxFraction");
        const scalar G = E/(2*(1 + nu));
        // Rayleigh time step (paper Eq. 34)
        const scalar dtR =
            constant::mathematical::pi*0.5*d*sqrt(rho/G)/(0.1631*nu + 0.8766);
        if (dtDem > maxFraction*dtR)
        {
            FatalErrorInFunction
                << "DEM time step " << dtDem << " s is " << 100*dtDem/dtR
                << " % of the Rayleigh time " << dtR
                << " s (E " << E << " Pa, d " << d << " m); allowed: <= "
                << 100*maxFraction << " %" << exit(FatalError);
        }
    }
}


void Foam::cfdemCloud::locate()
{
    const label n = x_.size();
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();

    // previous cells are the walks' seeds; particles new since then have none
    cells_.setSize(n, -1);

    boundBox bb(mesh_.bounds());
    bb.inflate(1e-9);

    labelList ownerRank(n, nProcs);
    forAll(x_, i)
    {
        if (r_[i] <= 0 || !bb.contains(x_[i]))
        {
            cells_[i] = -1;
            continue;
        }
        // previous cell as the walk's seed, octree otherwise
        cells_[i] = search_.findCell(x_[i], cells_[i]);
        if (cells_[i] >= 0)
        {
            ownerRank[i] = me;
        }
    }

    // a particle on a processor face is claimed by the lowest rank
    Pstream::listCombineGather(ownerRank, minEqOp<label>());
    Pstream::listCombineScatter(ownerRank);

    owned_.setSize(n);
    nLocated_ = 0;
    nTotal_ = 0;
    forAll(owned_, i)
    {
        owned_[i] = (ownerRank[i] == me);
        if (r_[i] > 0) ++nTotal_;
        if (ownerRank[i] < nProcs) ++nLocated_;
    }
}


void Foam::cfdemCloud::computeForces
(
    const volVectorField& U,
    const volScalarField& p,
    const volScalarField& nu
)
{
    const label n = x_.size();
    const scalar pi = constant::mathematical::pi;

    K_.setSize(n);
    K_ = 0;
    uf_.setSize(n);
    uf_ = Zero;
    fExplicit_.setSize(n);
    fExplicit_ = Zero;

    momentum_->reset();

    // the point values of U: once in frozenFlow, every step otherwise
    if (!UInterp_.valid() || solveLiquid())
    {
        UInterp_.reset(new interpolationCellPoint<vector>(U));
    }
    const interpolationCellPoint<vector>& UInterp = UInterp_();
    // the force models' fields (grad p, Du/Dt): once in frozenFlow too (on the
    // coarse mesh a grad of U every coupling step would cost more than the DEM)
    if (!forcesCorrected_ || solveLiquid())
    {
        for (forceModel& model : forces_)
        {
            model.correct(U, p);
        }
        forcesCorrected_ = true;
    }

    vector drag(Zero);
    scalar alphaSum = 0;
    label nAlpha = 0;
    forAll(x_, i)
    {
        if (!owned_[i])
        {
            continue;
        }
        const label c = cells_[i];
        alphaSum += alpha_[c];
        ++nAlpha;
        const scalar d = 2*r_[i];
        const scalar Vp = pi*pow3(d)/6;

        // the centre's cellPoint weights: found once, read by every field
        std::unique_ptr<cellPointWeight> weight;
        if (interpolate_)
        {
            weight.reset(new cellPointWeight(mesh_, x_[i], c));
        }
        const vector ufMean = weight ? UInterp.interpolate(*weight) : U[c];
        const particleState mean
        {
            i, x_[i], c, weight.get(), d, Vp, ufMean, ufMean - v_[i], alpha_[c], nu[c]*rhoF_
        };
        // the liquid's fluctuation at the particle (turbulentDispersion): every
        // model reads the liquid velocity with it
        vector fluctuation(Zero);
        for (forceModel& model : forces_)
        {
            fluctuation += model.fluctuation(mean);
        }
        const vector uf = ufMean + fluctuation;
        const vector ur = uf - v_[i];
        particleState s(mean);
        s.uf = uf;
        s.ur = ur;
        scalar K = 0;
        vector f(Zero);
        for (const forceModel& model : forces_)
        {
            model.add(s, K, f);
        }

        K_[i] = K;
        uf_[i] = uf;
        fExplicit_[i] = f;

        drag += K*ur;

        momentum_->add(c, K, v_[i], uf, U[c]);
    }
    momentum_->finish();
    for (forceModel& model : forces_)
    {
        model.endStep(owned_);
    }

    reduce(drag, sumOp<vector>());
    dragOnParticles_ = drag;
    reduce(alphaSum, sumOp<scalar>());
    reduce(nAlpha, sumOp<label>());
    alphaAtParticles_ = nAlpha > 0 ? alphaSum/nAlpha : 1;
}


void Foam::cfdemCloud::computeDdtAlpha(const bool first)
{
    if (twoWay())
    {
        ddtAlpha_->correct(ddtAlphaField_, alpha_, VUcell_, first);
    }
}


void Foam::cfdemCloud::writeDiagnostics(const volVectorField& U)
{
    sourceOnLiquid_ = totalSource(U);
    const scalar alphaMin = gMin(alpha_.primitiveField());

    // the continuity source (two-way only, zero otherwise): liquid volume
    // balance and first moment
    scalar liquidVolumeSource = 0;
    vector moment(Zero);
    if (twoWay())
    {
        const scalarField& ddt = ddtAlphaField_.primitiveField();
        const scalarField& V = mesh_.V();
        const vectorField& C = mesh_.C().primitiveField();
        forAll(ddt, celli)
        {
            const scalar s = ddt[celli]*V[celli];
            liquidVolumeSource += s;
            moment += s*C[celli];
        }
        reduce(liquidVolumeSource, sumOp<scalar>());
        reduce(moment, sumOp<vector>());
    }

    diagnostics_->write
    ({
        mesh_.time().value(), nTotal_, nLocated_, alphaMin, dragOnParticles_, sourceOnLiquid_, driftRel_,
        volumeInCells_, volumeOfParticles_, tCfd_, tDem_, tExchange_, liquidVolumeSource, moment,
        particleVolumeFlux_, alphaAtParticles_
    });
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cfdemCloud::evolve
(
    const volVectorField& U,
    const volScalarField& p,
    const volScalarField& nu
)
{
    const auto t0 = wallClock::now();
    const bool first = !started_;
    if (first)
    {
        // LIGGGHTS needs one run before the first coupling call
        exchange_->runDem(0);
        started_ = true;
        if (resume_)
        {
            // the coupling data and the per-atom forces the DEM held when the
            // restart was written: the next step starts exactly as in the
            // uninterrupted run
            exchange_->setForces(resumeK_, resumeUf_, resumeF_);
            const fileName restart
            (
                restart_.dir()/("liggghts.restart." + resumeTime_)
            );
            if (!exchange_->restoreForces(restart))
            {
                // without the per-atom forces of the write the first step
                // after it integrates forces recomputed from the full-step
                // velocities: the resumed run is no longer bitwise the same
                WarningInFunction
                    << restart << ".forces not found: the per-atom forces "
                    << "are recomputed, and the resumed run differs from an "
                    << "uninterrupted one at round-off level" << endl;
                exchange_->refreshForces();
            }
        }
    }

    exchange_->getParticles(x_, v_, r_);

    // drift over the last interval: the drag the particles felt at its start
    // against the same K and u_f with the velocities at its end
    if (K_.size() == x_.size() && mag(dragOnParticles_) > VSMALL)
    {
        vector dragEnd(Zero);
        forAll(K_, i)
        {
            if (owned_.size() == K_.size() && owned_[i])
            {
                dragEnd += K_[i]*(uf_[i] - v_[i]);
            }
        }
        reduce(dragEnd, sumOp<vector>());
        driftRel_ = mag(dragEnd - dragOnParticles_)/mag(dragOnParticles_);
    }

    locate();

    Vcell_.setSize(mesh_.nCells());
    // the volume flux only where the continuity source is formed from it
    VUcell_.setSize
    (
        twoWay() && ddtAlpha_->needsVolumeFlux() ? mesh_.nCells() : 0
    );
    // the void fraction only where something uses it: the liquid (two-way)
    // or the drag law's voidage factor; otherwise alpha stays 1
    if (voidFractionUsed())
    {
        voidFraction_->particleVolume
        (
            x_, v_, r_, cells_, owned_, search_, Vcell_, VUcell_
        );
        voidFraction_->voidFraction(Vcell_, alpha_);
        computeDdtAlpha(first);
        // conservation of the particle volume over the cells (before the clip)
        volumeInCells_ = gSum(Vcell_);
    }
    else
    {
        volumeInCells_ = std::numeric_limits<scalar>::quiet_NaN();
    }
    volumeOfParticles_ = 0;
    particleVolumeFlux_ = Zero;
    forAll(r_, i)
    {
        if (owned_[i])
        {
            const scalar Vp = 4.0/3.0*constant::mathematical::pi*pow3(r_[i]);
            volumeOfParticles_ += Vp;
            particleVolumeFlux_ += Vp*v_[i];
        }
    }
    reduce(volumeOfParticles_, sumOp<scalar>());
    reduce(particleVolumeFlux_, sumOp<vector>());

    computeForces(U, p, nu);
    exchange_->setForces(K_, uf_, fExplicit_);
    if (first && !resume_)
    {
        exchange_->refreshForces();
    }
    writeDiagnostics(U);
    const auto t1 = wallClock::now();

    exchange_->runDem(nDemSteps_);
    const auto t2 = wallClock::now();

    // the diagnostics count as exchange: the DEM time is the DEM's alone
    tExchange_ += seconds(t0, t1);
    tDem_ += seconds(t1, t2);
}


Foam::tmp<Foam::fvVectorMatrix>
Foam::cfdemCloud::momentumSource(volVectorField& U) const
{
    if (twoWay())
    {
        return momentum_->source(U);
    }
    return tmp<fvVectorMatrix>(new fvVectorMatrix(U, dimVol*dimVelocity/dimTime));
}


Foam::vector Foam::cfdemCloud::totalSource(const volVectorField& U) const
{
    return momentum_->total(U);
}


void Foam::cfdemCloud::readResumeForces()
{
    couplingRestart::forces c;
    if (!restart_.read(c))
    {
        return;
    }
    resumeK_.transfer(c.K);
    resumeUf_.transfer(c.uf);
    resumeF_.transfer(c.f);
    resume_ = true;
    resumeTime_ = mesh_.time().timeName();
    for (forceModel& model : forces_)
    {
        if (!model.stateName().empty())
        {
            model.readState(restart_.dir()/(model.stateName() + "." + resumeTime_));
        }
    }
}


void Foam::cfdemCloud::write()
{
    const Time& runTime = mesh_.time();
    if (runTime.writeTime())
    {
        // forces.<time> last, written whole (renamed into place): its presence
        // marks the write complete, the one a resume may start from; a run
        // killed before it resumes from the write before
        exchange_->writeRestart(restart_.dir()/("liggghts.restart." + runTime.timeName()));
        for (const forceModel& model : forces_)
        {
            if (!model.stateName().empty())
            {
                model.writeState(restart_.dir()/(model.stateName() + "." + runTime.timeName()));
            }
        }
        restart_.write(nDemSteps_, K_, uf_, fExplicit_);
    }
}


void Foam::cfdemCloud::finish()
{
    exchange_->finish();
    Info<< "Coupling wall time: CFD " << tCfd_ << " s, DEM " << tDem_
        << " s, exchange " << tExchange_ << " s" << endl;
    diagnostics_->writeTiming(tCfd_, tDem_, tExchange_);
}
