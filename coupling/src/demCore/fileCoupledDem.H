/*---------------------------------------------------------------------------*\
    demCore: the DEM side of the CFD-DEM erosion toolkit (plain C++, MPI, LIGGGHTS)

Description
    The DEM side of the twoWayFiles data exchange (fileExchange.H holds the
    protocol; the CFD side is cfdemCloud's twoWayFiles): the same sequence
    of calls as the embedded (twoWayMPI) coupling, with the arrays read from
    and written to files. demDriver -couple-files runs it.

\*---------------------------------------------------------------------------*/

#ifndef demCore_fileCoupledDem_H
#define demCore_fileCoupledDem_H

#include <string>

#include "liggghtsEngine.H"

namespace demCore
{

//- Run the DEM input, then one coupling interval per cfd2dem file until the
//  CFD side says stop; the event recorders of recorderFile ("" for none)
//  record throughout, with the wet-contact model of wetFile ("" for none).
//  Returns the number of coupling intervals run.
long runFileCoupledDem
(
    LiggghtsEngine& engine,
    const std::string& input,
    const std::string& recorderFile,
    const std::string& wetFile,
    const std::string& exchangeDir,
    double timeoutSeconds
);

} // End namespace demCore

#endif
