/*---------------------------------------------------------------------------*\
    demCore: the DEM side of the CFD-DEM erosion toolkit

Application
    demDriver

Description
    DEM-only driver: runs a rendered LIGGGHTS input through
    demCore::LiggghtsEngine on 1..N MPI ranks with the event recorders on
    (impacts, collisions, near-target snapshots) and writes the event tables
    (settings' outputDir, e.g. DEM/post/) at every write interval. Particle
    frames are dumped by the input itself (liggghts-input/contraction/
    output.in) and become VTK in the toolkit (steps/vtk_series.py).

Usage
    demDriver -in <input> -steps <N> [-recorders <file>] [-wet <file>] [-writeEvery <M>]
              [-screen <file>] [-log <file>] [-var <name> <value>]...
    demDriver -in <input> -couple-files <dir> [-timeout <s>] [-recorders <file>] ...

    -couple-files: the DEM side of the twoWayFiles data exchange: instead of
    a fixed number of steps, the driver exchanges the coupling arrays with
    couplingFoam through files in <dir> (demCore/fileExchange.H) until the
    CFD side writes <dir>/stop. Its own rank count is independent of the CFD.

    Run it in the DEM folder of a run directory (paths relative to it).
    Bad arguments, a missing input or settings file: one line on stderr,
    exit status 1, nothing written.

\*---------------------------------------------------------------------------*/

#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "eventTable.H"
#include "fileCoupledDem.H"
#include "fileExchange.H"
#include "liggghtsEngine.H"
#include "recorderSettingsIO.H"
#include "wetContactSettings.H"

namespace
{

struct Options
{
    std::string input;
    std::string recorders;
    std::string wet;
    std::string screen = "log.liggghts.screen";
    std::string log = "log.liggghts";
    long steps = -1;
    long writeEvery = 0;
    std::string coupleDir;
    double timeout = 600;
    std::vector<std::pair<std::string, std::string>> variables;
};

const char* const usage =
    "usage: demDriver -in <input> -steps <N> [-recorders <file>] [-wet <file>] [-writeEvery <M>]"
    " [-screen <file>] [-log <file>] [-var <name> <value>]...";


long toSteps(const std::string& option, const std::string& word)
{
    std::size_t used = 0;
    long value = -1;
    try
    {
        value = std::stol(word, &used);
    }
    catch (const std::exception&)
    {
        used = 0;
    }
    if (used != word.size() || value < 0)
    {
        throw std::runtime_error(option + " " + word + ": expected an integer >= 0");
    }
    return value;
}


Options parseArguments(int argc, char** argv)
{
    Options o;
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        auto next = [&](int n = 1) -> void
        {
            if (i + n >= argc) throw std::runtime_error(a + " needs " + std::to_string(n) + " value(s); " + usage);
        };
        if (a == "-in") { next(); o.input = argv[++i]; }
        else if (a == "-recorders") { next(); o.recorders = argv[++i]; }
        else if (a == "-wet") { next(); o.wet = argv[++i]; }
        else if (a == "-screen") { next(); o.screen = argv[++i]; }
        else if (a == "-log") { next(); o.log = argv[++i]; }
        else if (a == "-steps") { next(); o.steps = toSteps(a, argv[i + 1]); ++i; }
        else if (a == "-writeEvery") { next(); o.writeEvery = toSteps(a, argv[i + 1]); ++i; }
        else if (a == "-couple-files") { next(); o.coupleDir = argv[++i]; }
        else if (a == "-timeout")
        {
            next();
            o.timeout = double(toSteps(a, argv[i + 1]));
            ++i;
            if (o.timeout <= 0) throw std::runtime_error("-timeout must be > 0 s");
        }
        else if (a == "-var")
        {
            next(2);
            o.variables.emplace_back(argv[i + 1], argv[i + 2]);
            i += 2;
        }
        else
        {
            throw std::runtime_error("unknown option '" + a + "'; " + usage);
        }
    }
    if (o.input.empty()) throw std::runtime_error(std::string("-in is required; ") + usage);
    if (o.steps < 0 && o.coupleDir.empty())
    {
        throw std::runtime_error(std::string("-steps (or -couple-files) is required; ") + usage);
    }
    return o;
}


//- The DEM-only loop: steps in chunks of writeEvery, the tables at each write
void runDemOnly(demCore::LiggghtsEngine& engine, const Options& o)
{
    const bool recording = !o.recorders.empty();
    const demCore::RecorderSettings settings =
        recording ? demCore::readRecorderSettings(o.recorders) : demCore::RecorderSettings();
    engine.file(o.input);
    if (recording) engine.attachRecorders(settings);
    if (!o.wet.empty())
    {
        engine.attachWetContacts(demCore::readWetContactSettings(o.wet), settings.outputDir);
    }
    engine.run(0);

    const long chunk = o.writeEvery > 0 ? o.writeEvery : o.steps;
    long done = 0;
    const double wall0 = MPI_Wtime();
    while (done < o.steps)
    {
        const long n = std::min(chunk, o.steps - done);
        engine.run(n);
        done += n;
        engine.finishRecorders();
    }
    if (o.steps == 0) engine.finishRecorders();
    if (engine.rank() == 0)
    {
        std::printf
        (
            "demDriver: %ld steps, %d particles, t = %.9g s, wall time %.3f s\n",
            done, engine.nGlobal(), engine.time(), MPI_Wtime() - wall0
        );
    }
}

//- The DEM side of twoWayFiles (demCore::runFileCoupledDem) with its summary line
void runFileCoupled(demCore::LiggghtsEngine& engine, const Options& o)
{
    const double wall0 = MPI_Wtime();
    const long k = demCore::runFileCoupledDem(engine, o.input, o.recorders, o.wet, o.coupleDir, o.timeout);
    if (engine.rank() == 0)
    {
        std::printf
        (
            "demDriver: %ld coupling intervals through %s, %d particles, t = %.9g s, wall time %.3f s\n",
            k, o.coupleDir.c_str(), engine.nGlobal(), engine.time(), MPI_Wtime() - wall0
        );
    }
}

} // End anonymous namespace


int main(int argc, char** argv)
{
    MPI_Init(&argc, &argv);
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    int status = 0;
    std::string coupleDir;
    try
    {
        const Options options = parseArguments(argc, argv);
        coupleDir = options.coupleDir;
        demCore::LiggghtsEngine engine(MPI_COMM_WORLD, options.screen, options.log, options.variables);
        if (options.coupleDir.empty())
        {
            runDemOnly(engine, options);
        }
        else
        {
            runFileCoupled(engine, options);
        }
    }
    catch (const std::exception& e)
    {
        if (rank == 0)
        {
            std::cerr << "demDriver: error: " << e.what() << std::endl;
            if (!coupleDir.empty())
            {
                // tell a waiting CFD side
                demCore::fileExchange::touch(coupleDir + "/dem.failed");
            }
        }
        status = 1;
    }
    MPI_Finalize();
    return status;
}
