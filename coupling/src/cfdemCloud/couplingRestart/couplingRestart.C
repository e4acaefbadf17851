#include "couplingRestart.H"
#include "fileExchange.H"

Foam::couplingRestart::couplingRestart(const Time& runTime)
:
    runTime_(runTime)
{}


Foam::fileName Foam::couplingRestart::dir() const
{
    fileName dir(runTime_.globalPath()/".."/"DEM"/"restart");
    dir.clean();
    return dir;
}


void Foam::couplingRestart::write
(
    const label nSteps,
    const scalarField& Kin,
    const List<vector>& ufIn,
    const List<vector>& fIn
) const
{
    scalarField K(Kin);
    List<vector> uf(ufIn), f(fIn);
    Pstream::listCombineGather(K, plusEqOp<scalar>());
    Pstream::listCombineGather(uf, plusEqOp<vector>());
    Pstream::listCombineGather(f, plusEqOp<vector>());
    if (Pstream::master())
    {
        demCore::fileExchange::CfdForces c;
        c.nSteps = nSteps;
        c.Ksl.assign(K.begin(), K.end());
        c.uf.resize(3*uf.size());
        c.f.resize(3*f.size());
        forAll(uf, i)
        {
            for (direction d = 0; d < 3; ++d)
            {
                c.uf[3*i + d] = uf[i][d];
                c.f[3*i + d] = f[i][d];
            }
        }
        try
        {
            demCore::fileExchange::writeCfdForces(dir()/("forces." + runTime_.timeName()), c);
        }
        catch (const std::exception& err)
        {
            FatalErrorInFunction << err.what() << exit(FatalError);
        }
    }
}


bool Foam::couplingRestart::read(forces& out) const
{
    const fileName file(dir()/("forces." + runTime_.timeName()));
    if (runTime_.value() <= 0 || !isFile(file))
    {
        return false;
    }
    demCore::fileExchange::CfdForces c;
    try
    {
        c = demCore::fileExchange::readCfdForces(file);
    }
    catch (const std::exception& err)
    {
        FatalErrorInFunction << err.what() << exit(FatalError);
    }
    const label n = c.Ksl.size();
    out.nSteps = c.nSteps;
    out.K.setSize(n, Zero);
    out.uf.setSize(n, Zero);
    out.f.setSize(n, Zero);
    if (Pstream::master())
    {
        for (label i = 0; i < n; ++i)
        {
            out.K[i] = c.Ksl[i];
            out.uf[i] = vector(c.uf[3*i], c.uf[3*i + 1], c.uf[3*i + 2]);
            out.f[i] = vector(c.f[3*i], c.f[3*i + 1], c.f[3*i + 2]);
        }
    }
    Info<< "Resuming at time " << runTime_.timeName()
        << " with the DEM forces of " << file << endl;
    return true;
}
