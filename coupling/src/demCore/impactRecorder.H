/*---------------------------------------------------------------------------*\
    demCore: the DEM side of the CFD-DEM erosion toolkit (plain C++17, MPI, LIGGGHTS)

Class
    demCore::ImpactRecorder

Description
    Particle-wall contact events, evaluated every DEM step after the wall
    forces (post_force of a fix external placed after the wall fix).

    A particle is in contact with a wall mesh when the mesh's contact history
    (kept by the wall/gran fix with tangential history) lists a triangle for
    it. Onset = first step with a contact: the velocity at the post-force
    stage is still the pre-contact one (velocity Verlet: the contact force is
    applied in the following half kicks). End = first step without contact:
    the velocity then holds every contact force. One event per particle and
    wall mesh; a particle sliding over several triangles of a mesh stays in
    one event, its triangle is the nearest one at onset. The state of an open
    event lives in a property/atom fix and migrates with the particle.

    Row: id, layer, wall, tri, t_on, t_off, x y z, v_in, v_out, w_in, w_out,
    n (into the fluid, from the closest point of the triangle to the centre),
    plus step_on, step_off, complete (0: contact still open at the end of the
    run; t_off and the out values are then those of the last step).
    finish() can be called at any time (e.g. at every write time): it writes
    the closed events and the open ones as of now, and keeps recording.

\*---------------------------------------------------------------------------*/

#ifndef demCore_impactRecorder_H
#define demCore_impactRecorder_H

#include <string>
#include <vector>

#include "eventTable.H"
#include "recorderBase.H"

namespace LAMMPS_NS
{
class FixMeshSurface;
}

namespace demCore
{

class ImpactRecorder
:
    public RecorderBase
{
public:

    ImpactRecorder(LAMMPS_NS::LAMMPS* lmp, const RecorderSettings& settings);

    void evaluate(long step) override;
    long finish(MPI_Comm comm, long step) override;

    //- Patch names in mesh order
    const std::vector<std::string>& wallNames() const { return wallNames_; }

private:

    // Slot of one wall mesh in the per-particle state
    enum Slot { active, stepOn, tri, x0, v0 = x0 + 3, w0 = v0 + 3, n0 = w0 + 3, size = n0 + 3 };

    static const char* stateId;

    std::vector<std::string> wallNames_;
    std::vector<LAMMPS_NS::FixMeshSurface*> meshes_;
    EventTable table_;

    // Open-impact flags per wall and local particle, valid for order_
    AtomOrder order_;
    std::vector<std::vector<char>> open_;

    void findMeshes();
    void onset(int i, int mesh, long step, double* slot) const;
    void emit(EventTable& out, int i, int mesh, long step, const double* slot, bool complete) const;
};

} // End namespace demCore

#endif
