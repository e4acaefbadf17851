#include "couplingDiagnostics.H"

Foam::couplingDiagnostics::couplingDiagnostics(const Time& runTime, bool enabled)
:
    dir_(runTime.globalPath()/"postProcessing"/"coupling")
{
    if (enabled && Pstream::master())
    {
        mkDir(dir_);
        os_.reset(new OFstream(dir_/"couplingDiagnostics.dat"));
        os_()
            << "# time nTotal nLocated nOutside alphaMin"
            << " dragX dragY dragZ sourceX sourceY sourceZ balanceRelErr"
            << " intervalDriftRel particleVolumeInCells particleVolume"
            << " tCFD_s tDEM_s tExchange_s"
            << " liquidVolumeSource ddtAlphaMomentX ddtAlphaMomentY"
            << " ddtAlphaMomentZ particleVolumeFluxX particleVolumeFluxY"
            << " particleVolumeFluxZ alphaAtParticles" << nl;
        os_().precision(12);
    }
}


void Foam::couplingDiagnostics::write(const row& r)
{
    if (!os_.valid())
    {
        return;
    }
    const scalar scale = max(mag(r.drag), VSMALL);
    os_()
        << r.time << ' ' << r.nTotal << ' ' << r.nLocated << ' '
        << r.nTotal - r.nLocated << ' ' << r.alphaMin << ' '
        << r.drag.x() << ' ' << r.drag.y() << ' '
        << r.drag.z() << ' ' << r.source.x() << ' '
        << r.source.y() << ' ' << r.source.z() << ' '
        << mag(r.drag + r.source)/scale << ' '
        << r.intervalDriftRel << ' ' << r.particleVolumeInCells << ' ' << r.particleVolume << ' '
        << r.tCfd << ' ' << r.tDem << ' ' << r.tExchange << ' '
        << r.liquidVolumeSource << ' ' << r.ddtAlphaMoment.x() << ' ' << r.ddtAlphaMoment.y()
        << ' ' << r.ddtAlphaMoment.z() << ' ' << r.particleVolumeFlux.x() << ' '
        << r.particleVolumeFlux.y() << ' ' << r.particleVolumeFlux.z()
        << ' ' << r.alphaAtParticles << endl;
}


void Foam::couplingDiagnostics::writeTiming(scalar tCfd, scalar tDem, scalar tExchange) const
{
    if (Pstream::master())
    {
        OFstream os(dir_/"timing.dat");
        os  << "tCFD_s " << tCfd << nl << "tDEM_s " << tDem << nl
            << "tExchange_s " << tExchange << nl;
    }
}
