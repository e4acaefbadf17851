/*---------------------------------------------------------------------------*\
    demCore: the DEM side of the CFD-DEM erosion toolkit (plain C++17, MPI, LIGGGHTS)

Description
    demCore::WetContactSettings: what selects and parameterises the wet-
    contact model (the liquid film between a particle and a wall or another
    particle), read by readWetContactSettings from a "key value..." file
    (keyValueFile.H) rendered from liggghts-input/common/wetContacts.txt:

        model        none | lubrication   (WetContactModel's run-time table)
        viscosity    the (Newtonian) liquid's viscosity [Pa s]
        powerLawK, powerLawN, viscosityMin, viscosityMax
                     a power-law liquid (K [Pa s^n] > 0): the film's
                     viscosity is K g^(n-1) at the film's own shear rate g,
                     clipped to [viscosityMin, viscosityMax] (lubrication.H)
        roughness    gap [m] between the mean surfaces when the asperities
                     touch (the dry contact begins): the film's thickness is
                     the contact gap plus it; in overlap only the dry
                     contact acts
        outerCutoff  gap in particle radii (pairs: reduced radii) up to which
                     the film force acts in full; it fades linearly to zero
                     at twice that gap
        pairs        yes | no: also between particles
        wallFiles    the wall STLs, as the wall fix reads them

\*---------------------------------------------------------------------------*/

#ifndef demCore_wetContactSettings_H
#define demCore_wetContactSettings_H

#include <string>
#include <vector>

namespace demCore
{

struct WetContactSettings
{
    std::string model = "none";
    double viscosity = -1;
    double powerLawK = 0;
    double powerLawN = 1;
    double viscosityMin = 0;
    double viscosityMax = 1e300;
    double roughness = 0;
    double outerCutoff = 2;
    bool pairs = true;
    std::vector<std::string> wallFiles;
};

//- Read and check the settings file (one-line std::runtime_error otherwise)
WetContactSettings readWetContactSettings(const std::string& path);

} // End namespace demCore

#endif
