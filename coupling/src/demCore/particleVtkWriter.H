/*---------------------------------------------------------------------------*\
    demCore: the DEM side of the CFD-DEM erosion toolkit (plain C++17, MPI, LIGGGHTS)

Description
    Legacy VTK (ASCII polydata) of the particles for ParaView: one vertex per
    present id (radius > 0) with id, atom type (its layer: 2 = I, 3 = J,
    4 = F, as layerOfType of recorders.txt), radius and velocity. Written
    atomically by the caller's rank (call it on one rank).

SourceFiles
    particleVtkWriter.C

\*---------------------------------------------------------------------------*/

#ifndef demCore_particleVtkWriter_H
#define demCore_particleVtkWriter_H

#include <string>
#include <vector>

namespace demCore
{

void writeParticlesVtk
(
    const std::string& path,
    double time,
    const std::vector<double>& x,
    const std::vector<double>& v,
    const std::vector<double>& r,
    const std::vector<int>& type
);

} // End namespace demCore

#endif
