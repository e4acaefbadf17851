#include "twoWayFiles.H"
#include "addToRunTimeSelectionTable.H"
#include "Time.H"
#include "OSspecific.H"

#include "fileExchange.H"

namespace Foam
{
namespace dataExchanges
{
    defineTypeNameAndDebug(twoWayFiles, 0);
    addToRunTimeSelectionTable(dataExchange, twoWayFiles, dictionary);
}
}

namespace fx = demCore::fileExchange;


namespace
{
    //- The exchange folder, relative ones from the case folder
    Foam::fileName exchangeDir(const Foam::fileName& given, const Foam::fvMesh& mesh)
    {
        Foam::fileName dir(given.isAbsolute() ? given : mesh.time().globalPath()/given);
        dir.clean();
        return dir;
    }
}


Foam::dataExchanges::twoWayFiles::twoWayFiles
(
    const dictionary& dict,
    const fvMesh& mesh
)
:
    dataExchange(dict, mesh, typeName),
    dir_(exchangeDir(coeffs_.getOrDefault<fileName>("exchangeDir", "../exchange"), mesh)),
    timeout_(coeffs_.getOrDefault<scalar>("timeout", 600)),
    endpoint_(dir_, timeout_),
    steps_(0),
    dt_(0),
    haveState_(false),
    restartPending_(false)
{
    if (timeout_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "couplingProperties: twoWayFilesCoeffs.timeout " << timeout_
            << " out of range; allowed: > 0" << exit(FatalIOError);
    }

    Info<< "Waiting for the DEM (demDriver -couple-files " << dir_ << ")"
        << endl;
    readState();
}


void Foam::dataExchanges::twoWayFiles::readState()
{
    try
    {
        fx::DemState s;
        if (!endpoint_.receiveState(s, Pstream::master()))
        {
            FatalErrorInFunction
                << "twoWayFiles: the DEM side stopped (" << dir_/"dem.failed"
                << ")" << exit(FatalError);
        }
        dt_ = s.dt;
        x_.swap(s.x);
        v_.swap(s.v);
        r_.swap(s.r);
    }
    catch (const std::exception& err)
    {
        FatalErrorInFunction << err.what() << exit(FatalError);
    }
    haveState_ = true;
}


void Foam::dataExchanges::twoWayFiles::runDem(label nSteps)
{
    if (nSteps == 0)
    {
        // the DEM ran its setup ("run 0") before writing dem2cfd.0
        return;
    }
    sendForces(nSteps);
    steps_ += nSteps;
    haveState_ = false;
}


void Foam::dataExchanges::twoWayFiles::sendForces(label nSteps)
{
    fx::CfdForces c;
    if (Pstream::master())
    {
        c.nSteps = nSteps;
        c.writeRestart = restartPending_;
        c.restartFile = restartFile_;
        c.Ksl = Ksl_;
        c.uf = uf_;
        c.f = f_;
    }
    try
    {
        endpoint_.sendForces(c, Pstream::master());
    }
    catch (const std::exception& err)
    {
        FatalErrorInFunction << err.what() << exit(FatalError);
    }
    restartPending_ = false;
}


void Foam::dataExchanges::twoWayFiles::getParticles
(
    List<point>& x,
    List<vector>& v,
    scalarField& r
)
{
    if (!haveState_)
    {
        readState();
    }
    toLists(x_, v_, r_, x, v, r);
}


void Foam::dataExchanges::twoWayFiles::setForces
(
    const scalarField& Ksl,
    const List<vector>& uf,
    const List<vector>& fExplicit
)
{
    // each particle's row is non-zero on one rank: the sum is the full array
    scalarField K(Ksl);
    List<vector> u(uf), f(fExplicit);
    Pstream::listCombineGather(K, plusEqOp<scalar>());
    Pstream::listCombineGather(u, plusEqOp<vector>());
    Pstream::listCombineGather(f, plusEqOp<vector>());

    const label n = K.size();
    Ksl_.assign(n, 0.0);
    uf_.assign(3*n, 0.0);
    f_.assign(3*n, 0.0);
    if (Pstream::master())
    {
        for (label i = 0; i < n; ++i)
        {
            Ksl_[i] = K[i];
            for (direction c = 0; c < 3; ++c)
            {
                uf_[3*i + c] = u[i][c];
                f_[3*i + c] = f[i][c];
            }
        }
    }
}


void Foam::dataExchanges::twoWayFiles::writeRestart(const fileName& file)
{
    // sent with the next interval: the DEM writes it before running on
    restartPending_ = true;
    restartFile_ = file;
    if (Pstream::master())
    {
        mkDir(file.path());
    }
}


void Foam::dataExchanges::twoWayFiles::finish()
{
    if (restartPending_)
    {
        sendForces(0);
    }
    if (Pstream::master())
    {
        fx::touch(dir_/"stop");
    }
}
