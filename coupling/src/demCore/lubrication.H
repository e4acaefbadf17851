/*---------------------------------------------------------------------------*\
    demCore: the DEM side of the CFD-DEM erosion toolkit (plain C++17, MPI, LIGGGHTS)

Class
    demCore::Lubrication (WetContactModel "lubrication")

Description
    The normal force of the liquid film squeezed between a particle and a
    wall, or between two particles, as the particle's surface gap delta
    closes or opens (docs/wet-contacts.md):

    - particle-wall: the part of Brenner's (1961) exact resistance that the
      coupling's drag (Stokes' 6 pi mu a v far from walls) does not carry,
          F = -6 pi mu a (lambda(delta/a) - 1) v_n,
      lambda from BrennerCorrection, v_n the velocity along the wall normal;
    - particle-particle: the leading squeeze-film term between spheres of
      radii a_i, a_j (reduced radius a* = a_i a_j/(a_i + a_j)),
          F = -6 pi mu a*^2 v_n / delta,
      v_n the normal relative velocity, equal and opposite on the two.

    delta is the film's thickness, the gap between the mean surfaces: the
    contact gap (to the asperity tips, zero where the dry Hertz-Mindlin
    contact begins) plus the roughness. Both act in full for contact gaps up
    to outerCutoff x (a or a*), fade linearly to zero at twice that gap and
    vanish in overlap, where the dry contact acts alone.

    The force is implicit in the gap velocity: with the coefficient
    c = F/v_n, the mass m (pairs: the reduced mass), the half-step normal
    velocity v_n the force is evaluated at (velocity Verlet) and the other
    forces f on the atom(s) at this stage, it is
        F = -c u_n / (1 + c dt/m),   u_n = v_n + dt f_n/m,
    the film force at the velocity the step ends with (backward Euler): it
    never reverses the approach however thin the gap (c dt/m reaches ~1 at
    the asperities' contact in the crosslinked liquid; explicit, it would
    oscillate), and under a steady force f it gives the steady v_n = f/c.
    The fix is defined after the DEM input's fixes, so f holds the pair,
    wall, body and coupling forces of the step.

    The film's viscosity is the liquid's (Newtonian); for a power-law liquid
    it is K g^(n-1), clipped to [viscosityMin, viscosityMax], at the film's
    own shear rate: the squeeze flow out of a gap delta under a sphere of
    radius a (pairs: a*) closing at v_n has its largest wall shear rate
        g = (27/16) sqrt(2/3) |v_n| sqrt(a/delta)/delta,
    at r^2 = 2 a delta/3 (film thickness h = delta + r^2/(2a), radial flow
    rate pi r^2 v_n, parabolic profile):
    1e3 - 1e6 1/s for the paper's particles, far above the bulk flow's, so
    a shear-thinning liquid is thin in the film.

    The walls' triangles and the pairs within reach come from lists rebuilt
    when an atom has moved half their margin (one particle radius).

    Pairs across ranks: each rank applies the force to its own atom, from
    the same positions and velocities (the ghost copies), so the two forces
    are equal and opposite to the last bit; the ghost cut-off must reach
    2 a_max + 2 outerCutoff a*_max + skin (communicate ... cutoff).

SourceFiles
    lubrication.C

\*---------------------------------------------------------------------------*/

#ifndef demCore_lubrication_H
#define demCore_lubrication_H

#include <utility>
#include <vector>

#include "atomOrder.H"
#include "brennerCorrection.H"
#include "wallSurfaces.H"
#include "wetContactModel.H"

namespace demCore
{

class Lubrication : public WetContactModel
{
public:

    Lubrication(LAMMPS_NS::LAMMPS* lmp, MPI_Comm comm, const WetContactSettings& settings);

    //- The film force coefficient c/(6 pi mu a) of a contact gap (lambda - 1
    //  at the film's thickness, faded as described above); 0 outside the film
    //  and in overlap
    double wallCoefficient(double gap, double radius) const;

    //- The same for a pair: a*/delta (faded); 0 outside the film and in overlap
    double pairCoefficient(double gap, double reducedRadius) const;

    //- Write outputDir/wetContacts.json: steps with a film, the work the
    //  films did on the particles (J) and their impulse on the walls (N s)
    virtual void finish(const std::string& outputDir);

protected:

    virtual void addForces(long step, int nLocal, double** fExt);

private:

    BrennerCorrection lambda_;
    WallSurfaces walls_;
    double binnedRadius_ = 0;

    long lastStep_ = -1;
    bool checkedGhosts_ = false;

    // totals (this rank), over the steps evaluated once
    double wallWork_ = 0;
    double pairWork_ = 0;
    double wallImpulse_[3] = {0, 0, 0};
    long wallFilmSteps_ = 0;
    long pairFilmSteps_ = 0;

    //- The film lists: per local atom the wall triangles, and the atom pairs,
    //  within the films' reach plus a margin; kept while every atom (local and
    //  ghost) moves less than half the margin and LIGGGHTS keeps its atom
    //  order, so that the search runs every few tens of steps, not every step
    struct Lists
    {
        AtomOrder order;
        double margin = 0;
        std::vector<double> x0;
        std::vector<std::vector<int>> walls;
        std::vector<std::pair<int, int>> pairs;
    } lists_;

    bool listsCurrent(int nLocal) const;
    void buildLists(int nLocal);

    double fade(double gap, double full) const;

    //- The film's thickness: the gap between the mean surfaces, the contact
    //  gap (to the asperity tips, where the dry contact begins) plus the
    //  roughness
    double filmGap(double gap) const { return gap + settings_.roughness; }

    //- The film's viscosity at a closing speed over a contact gap, radius a
    double filmViscosity(double vn, double gap, double radius) const;
    void wallForces(int nLocal, double** fExt, bool count);
    void pairForces(int nLocal, double** fExt, bool count);
    void checkGhostCutoff(double maxRadius) const;
};

} // End namespace demCore

#endif
