/*---------------------------------------------------------------------------*\
    CFD-DEM erosion toolkit -- coupling library

Class
    Foam::couplingDiagnostics

Description
    couplingFoam's own records in postProcessing/coupling/ (master rank):
        couplingDiagnostics.dat  one row per coupling step (the header line
                                 names the columns; read by column name:
                                 scripts/contraction/steps/coupling_output.py)
        timing.dat               the run's wall-time split, at the end

SourceFiles
    couplingDiagnostics.C

\*---------------------------------------------------------------------------*/

#ifndef couplingDiagnostics_H
#define couplingDiagnostics_H

#include "fvCFD.H"
#include "OFstream.H"

namespace Foam
{

class couplingDiagnostics
{
public:

    //- One coupling step's row
    struct row
    {
        scalar time;
        label nTotal, nLocated;
        scalar alphaMin;
        vector drag, source;
        scalar intervalDriftRel, particleVolumeInCells, particleVolume;
        scalar tCfd, tDem, tExchange;
        scalar liquidVolumeSource;
        vector ddtAlphaMoment, particleVolumeFlux;
        scalar alphaAtParticles;
    };

private:

        fileName dir_;
        autoPtr<OFstream> os_;

public:

    //- Open couplingDiagnostics.dat (when enabled) below the case
    couplingDiagnostics(const Time& runTime, bool enabled);

    //- Append one row (master rank)
    void write(const row& r);

    //- timing.dat with the run's wall-time split (master rank)
    void writeTiming(scalar tCfd, scalar tDem, scalar tExchange) const;
};

} // End namespace Foam

#endif
