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

    Contact phases: the normal velocity v.n (n the onset normal, positive away
    from the wall) is negative while the overlap grows (compression) and turns
    positive while it shrinks (restitution). The first normal bounce ends at
    the separation, or, if the particle stays in contact (pressed by the
    liquid), at the first step at which v.n, once positive, is no longer: the
    overlap has stopped shrinking. Its step, velocity and spin are step_b,
    t_b, v_b, w_b; for a dry ballistic bounce they are the end state. Over the
    contact the recorder integrates the liquid's force on the particle, F =
    Ksl (u_f - v) + dragforce of fix couple/cfd/force/implicit (zero without
    a liquid), into the impulses J_b (onset to step_b) and J (onset to the
    end), so that the wall's own share of the velocity change is
    v_out - v_in - J/m - g (t_off - t_on); path is the length the particle
    slid along the wall (the integral of |v - (v.n) n| dt) and x_off, y_off,
    z_off its centre at the end. The implicit part is evaluated with the
    velocity of the post-force stage, not the one the integrator solves
    for: an error of about Ksl dt / m per step (1.7 % for the paper's
    particle at dt = 2e-6 s in the crosslinked fluid).
    finish() can be called at any time (e.g. at every write time): it writes
    the closed events and the open ones as of now, and keeps recording.

\*---------------------------------------------------------------------------*/

#ifndef demCore_impactRecorder_H
#define demCore_impactRecorder_H

#include <string>
#include <vector>

#include "contactGeometry.H"
#include "eventTable.H"
#include "recorderBase.H"

namespace LAMMPS_NS
{
class Fix;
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
    enum Slot
    {
        active, stepOn, tri, x0, v0 = x0 + 3, w0 = v0 + 3, n0 = w0 + 3,
        phase = n0 + 3,     // 0 compression, 1 restitution, 2 first bounce over
        stepB, vB, wB = vB + 3, JB = wB + 3, J = JB + 3, path = J + 3,
        size
    };

    static const char* stateId;

    std::vector<std::string> wallNames_;
    std::vector<LAMMPS_NS::FixMeshSurface*> meshes_;
    EventTable table_;

    // Open-impact flags per wall and local particle, valid for order_
    AtomOrder order_;
    std::vector<std::vector<char>> open_;

    // The liquid's coupling force (fix couple/cfd/force/implicit), if any
    LAMMPS_NS::Fix* Ksl_ = nullptr;
    LAMMPS_NS::Fix* uf_ = nullptr;
    LAMMPS_NS::Fix* drag_ = nullptr;

    void findMeshes();
    void findLiquidForce();
    Vec3 liquidForce(int i) const;
    void onset(int i, int mesh, long step, double* slot) const;
    void during(int i, long step, double* slot) const;
    static void endBounce(double* slot, long step, const double* v, const double* w);
    void emit(EventTable& out, int i, int mesh, long step, const double* slot, bool complete) const;
};

} // End namespace demCore

#endif
