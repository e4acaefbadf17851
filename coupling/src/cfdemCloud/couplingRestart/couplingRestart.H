/*---------------------------------------------------------------------------*\
    CFD-DEM erosion toolkit -- coupling library

Class
    Foam::couplingRestart

Description
    The coupling's restart records in DEM/restart/ (beside the LIGGGHTS
    restart files the data exchange writes): at every write time the
    coupling arrays the DEM holds (forces.<time>: the implicit coefficient,
    the liquid velocity at the particles and the explicit force of each
    particle, demCore::fileExchange's CfdForces); on a resume they are read
    back, so that the first step after it integrates what the uninterrupted
    run integrated (docs/run-directory.md, "Resuming").

SourceFiles
    couplingRestart.C

\*---------------------------------------------------------------------------*/

#ifndef couplingRestart_H
#define couplingRestart_H

#include "fvCFD.H"

namespace Foam
{

class couplingRestart
{
        const Time& runTime_;

public:

    //- The coupling arrays of a write, one row per particle (id - 1)
    struct forces
    {
        label nSteps = 0;
        scalarField K;
        List<vector> uf, f;
    };

    explicit couplingRestart(const Time& runTime);

    //- DEM/restart/ beside the CFD case
    fileName dir() const;

    //- forces.<time> of the current time (global arrays: each particle's row
    //  is non-zero on its owner rank only; summed onto the master)
    void write(const label nSteps, const scalarField& K, const List<vector>& uf, const List<vector>& f) const;

    //- The records of the current time when resuming from one (the master
    //  rank holds the rows, the others zeros): false when there is none
    bool read(forces& out) const;
};

} // End namespace Foam

#endif
