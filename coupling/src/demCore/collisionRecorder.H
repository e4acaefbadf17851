/*---------------------------------------------------------------------------*\
    demCore: the DEM side of the CFD-DEM erosion toolkit (plain C++17, MPI, LIGGGHTS)

Class
    demCore::CollisionRecorder

Description
    Particle-particle contact events, evaluated every DEM step at the
    post-force stage. Two spheres touch when |x_i - x_j| < r_i + r_j (the
    granular pair style's own test, on the same positions). The pair is
    owned by its lower id i: the rank that owns i finds every partner among
    its local and ghost atoms (the ghost cut-off exceeds the contact
    distance) and keeps the open contacts in i's property/atom state, which
    migrates with i. Onset = first step in contact (velocities still
    pre-collision); end = first step apart (every contact force applied).

    A new contact is recorded only when the midpoint of the two centres lies
    within settings.collisionDistance of the target (negative: everywhere).
    A particle holds at most maxOpen open contacts; further ones are counted
    as dropped and reported at finish.

    Row: id_i, id_j, layer_i, layer_j, t_on, t_off, centres at onset,
    velocities and angular velocities at onset and end, n (unit, i -> j, at
    onset), plus vn_in = (v_i - v_j).n at onset (> 0: approaching),
    vn_out = (v_i - v_j).n' at the end with the end normal n', step_on,
    step_off, complete.

\*---------------------------------------------------------------------------*/

#ifndef demCore_collisionRecorder_H
#define demCore_collisionRecorder_H

#include <array>
#include <unordered_map>
#include <vector>

#include "eventTable.H"
#include "recorderBase.H"

namespace demCore
{

class CollisionRecorder
:
    public RecorderBase
{
public:

    static constexpr int maxOpen = 6;

    CollisionRecorder(LAMMPS_NS::LAMMPS* lmp, const RecorderSettings& settings);

    void evaluate(long step) override;
    long finish(MPI_Comm comm, long step) override;

private:

    enum Slot
    {
        partner, stepOn, xi, xj = xi + 3, vi = xj + 3, vj = vi + 3, wi = vj + 3, wj = wi + 3,
        n = wj + 3, layerJ = n + 3, size
    };

    static const char* stateId;

    EventTable table_;
    long dropped_ = 0;

    // Index of local + ghost atoms (tag -> index, spatial bins) and the local
    // atoms that can take part in a recorded contact before the next
    // re-neighbouring: kept from one neighbour-list build to the next
    AtomOrder order_;
    std::unordered_map<int, int> tagToIndex_;
    std::unordered_map<long long, std::vector<int>> bins_;
    std::vector<std::array<long long, 3>> binOf_;
    double binSize_ = 0;
    std::vector<int> candidates_;
    std::vector<int> candidatesNow_;

    static bool isOpen(const double* slots);
    bool inReach(int i, double margin) const;
    void buildIndex(double drift);
    void refresh();
    void partnersOf(int i, std::vector<int>& js) const;
    void emit(EventTable& out, int i, int j, long step, const double* slot, bool complete) const;
};

} // End namespace demCore

#endif
