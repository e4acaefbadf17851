/*---------------------------------------------------------------------------*\
    CFD-DEM erosion toolkit -- coupling library

Class
    Foam::dataExchanges::twoWayFiles

Description
    The DEM runs as a separate program (demDriver -couple-files DIR, its own
    MPI job, possibly on another host sharing the file system) and the two
    sides swap the same per-particle arrays as twoWayMPI through files in an
    exchange directory, in binary, written atomically (temp file + rename)
    and polled every millisecond (protocol: demCore/fileExchange.H). The CFD
    and DEM rank counts are independent. Gives the same trajectories as
    twoWayMPI.

    \verbatim
        dataExchangeModel twoWayFiles;
        twoWayFilesCoeffs
        {
            exchangeDir  "../exchange";   // relative to the case
            timeout      600;             // s to wait for the DEM
        }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef dataExchanges_twoWayFiles_H
#define dataExchanges_twoWayFiles_H

#include "dataExchange.H"
#include "fileExchange.H"

#include <vector>

namespace Foam
{
namespace dataExchanges
{

class twoWayFiles
:
    public dataExchange
{
    fileName dir_;
    scalar timeout_;

    //- The protocol's CFD side: the interval index and its files
    demCore::fileExchange::CfdEndpoint endpoint_;

    //- DEM steps run so far
    label steps_;

    scalar dt_;

    // the DEM state of the current interval (read lazily)
    std::vector<double> x_, v_, r_;
    bool haveState_;

    // forces to send with the next run
    std::vector<double> Ksl_, uf_, f_;

    bool restartPending_;
    fileName restartFile_;

    void readState();

    void sendForces(label nSteps);

public:

    TypeName("twoWayFiles");

    twoWayFiles(const dictionary& dict, const fvMesh& mesh);

    virtual ~twoWayFiles() = default;

    virtual scalar demDt() const { return dt_; }
    virtual label demStep() const { return steps_; }
    virtual void runDem(label nSteps);
    virtual void getParticles(List<point>& x, List<vector>& v, scalarField& r);
    virtual void setForces
    (
        const scalarField& Ksl,
        const List<vector>& uf,
        const List<vector>& fExplicit
    );
    virtual void writeRestart(const fileName& file);
    virtual void finish();
};

} // End namespace dataExchanges
} // End namespace Foam

#endif
