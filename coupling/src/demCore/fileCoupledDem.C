#include "fileCoupledDem.H"

#include <algorithm>

#include <mpi.h>

#include "eventTable.H"
#include "fileExchange.H"
#include "recorderSettingsIO.H"
#include "wetContactSettings.H"

long demCore::runFileCoupledDem
(
    LiggghtsEngine& engine,
    const std::string& input,
    const std::string& recorderFile,
    const std::string& wetFile,
    const std::string& exchangeDir,
    double timeoutSeconds
)
{
    namespace fx = demCore::fileExchange;
    const bool recording = !recorderFile.empty();
    const RecorderSettings settings = recording ? readRecorderSettings(recorderFile) : RecorderSettings();
    engine.file(input);
    if (recording) engine.attachRecorders(settings);
    if (!wetFile.empty()) engine.attachWetContacts(readWetContactSettings(wetFile), settings.outputDir);
    engine.run(0);

    fx::DemEndpoint endpoint(exchangeDir, timeoutSeconds);
    const bool rank0 = engine.rank() == 0;
    auto sendState = [&]()
    {
        fx::DemState s;
        engine.getParticles(s.x, s.v, s.r);
        s.dt = engine.dt();
        endpoint.sendState(s, rank0);
    };

    sendState();
    fx::CfdForces c;
    while (endpoint.receiveForces(c, rank0))
    {
        if (c.writeRestart)
        {
            const std::string::size_type slash = c.restartFile.rfind('/');
            if (rank0 && slash != std::string::npos)
            {
                makeDirectories(c.restartFile.substr(0, slash));
            }
            MPI_Barrier(engine.comm());
            engine.command("write_restart " + c.restartFile);
            engine.finishRecorders();
        }
        if (!rank0)
        {
            // LIGGGHTS sums over the ranks: the full arrays count once
            std::fill(c.Ksl.begin(), c.Ksl.end(), 0.0);
            std::fill(c.uf.begin(), c.uf.end(), 0.0);
            std::fill(c.f.begin(), c.f.end(), 0.0);
        }
        engine.setDrag(c.Ksl, c.uf, c.f);
        if (endpoint.interval() == 1)
        {
            engine.command("run 0 post no");
        }
        engine.run(c.nSteps);
        sendState();
    }
    engine.finishRecorders();
    return endpoint.interval();
}
