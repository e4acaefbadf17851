#include "collisionRecorder.H"

#include <algorithm>
#include <cmath>
#include <iostream>

#include "contactGeometry.H"

#include "lammps.h"
#include "atom.h"

namespace demCore
{

const char* CollisionRecorder::stateId = "demCorePairState";

static std::vector<EventTable::Column> collisionColumns()
{
    using K = EventTable::Kind;
    std::vector<EventTable::Column> c =
    {
        {"id_i", K::Integer}, {"id_j", K::Integer}, {"layer_i", K::Layer}, {"layer_j", K::Layer},
        {"t_on", K::Real}, {"t_off", K::Real}
    };
    for (const char* v : {"xi", "yi", "zi", "xj", "yj", "zj",
                          "vxi_in", "vyi_in", "vzi_in", "vxj_in", "vyj_in", "vzj_in",
                          "vxi_out", "vyi_out", "vzi_out", "vxj_out", "vyj_out", "vzj_out",
                          "wxi_in", "wyi_in", "wzi_in", "wxj_in", "wyj_in", "wzj_in",
                          "wxi_out", "wyi_out", "wzi_out", "wxj_out", "wyj_out", "wzj_out",
                          "nx", "ny", "nz", "vn_in", "vn_out"})
    {
        c.push_back({v, K::Real});
    }
    c.push_back({"step_on", K::Integer});
    c.push_back({"step_off", K::Integer});
    c.push_back({"complete", K::Integer});
    return c;
}


CollisionRecorder::CollisionRecorder(LAMMPS_NS::LAMMPS* lmp, const RecorderSettings& settings)
:
    RecorderBase(lmp, settings),
    table_("collisions.csv", collisionColumns(), {"t_on", "id_i", "id_j"})
{
    definePerParticleState(stateId, maxOpen*Slot::size);
}


namespace
{

long long binKey(long long ix, long long iy, long long iz)
{
    constexpr long long offset = 1LL << 20;
    return ((ix + offset) << 42) | ((iy + offset) << 21) | (iz + offset);
}

} // End anonymous namespace


bool CollisionRecorder::isOpen(const double* slots)
{
    for (int s = 0; s < maxOpen; ++s)
    {
        if (slots[s*Slot::size + Slot::partner] > 0.5) return true;
    }
    return false;
}


bool CollisionRecorder::inReach(int i, double margin) const
{
    const LAMMPS_NS::Atom& atom = *lmp_->atom;
    return settings_.collisionDistance < 0
        || distanceToTarget(settings_, atom.x[i]) <= settings_.collisionDistance + 2*atom.radius[i] + margin;
}


void CollisionRecorder::buildIndex(double drift)
{
    const LAMMPS_NS::Atom& atom = *lmp_->atom;
    const int nAll = atom.nlocal + atom.nghost;
    double rMax = 0;
    for (int i = 0; i < nAll; ++i) rMax = std::max(rMax, atom.radius[i]);
    // two atoms in contact now were at most 2 rMax + 2 drift apart when the
    // bins were filled: they sit in neighbouring bins of that size
    binSize_ = rMax > 0 ? 2.0*(rMax + drift) : 1.0;

    tagToIndex_.clear();
    bins_.clear();
    binOf_.resize(std::size_t(nAll));
    for (int i = 0; i < nAll; ++i)
    {
        // local atoms first: a ghost image never hides the owned copy
        tagToIndex_.emplace(atom.tag[i], i);
        auto& c = binOf_[std::size_t(i)];
        for (int d = 0; d < 3; ++d) c[d] = static_cast<long long>(std::floor(atom.x[i][d]/binSize_));
        bins_[binKey(c[0], c[1], c[2])].push_back(i);
    }
}


void CollisionRecorder::refresh()
{
    // Indices, bins and the candidate superset are rebuilt when LIGGGHTS
    // re-neighboured, and every step when the drift is not bounded
    const double drift = maxDrift();
    const AtomOrder order = atomOrder();
    if (drift >= 0 && order == order_) return;
    order_ = order;

    double** st = stateArray(stateId);
    candidates_.clear();
    for (int i = 0; i < lmp_->atom->nlocal; ++i)
    {
        if (isOpen(st[i]) || inReach(i, std::max(drift, 0.0))) candidates_.push_back(i);
    }
    if (!candidates_.empty()) buildIndex(std::max(drift, 0.0));
}


void CollisionRecorder::partnersOf(int i, std::vector<int>& js) const
{
    const LAMMPS_NS::Atom& atom = *lmp_->atom;
    js.clear();
    const auto& c = binOf_[std::size_t(i)];
    const double* xi0 = atom.x[i];
    for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
    for (int dz = -1; dz <= 1; ++dz)
    {
        const auto bin = bins_.find(binKey(c[0] + dx, c[1] + dy, c[2] + dz));
        if (bin == bins_.end()) continue;
        for (const int j : bin->second)
        {
            if (atom.tag[j] <= atom.tag[i]) continue;
            const Vec3 d = sub(toVec(atom.x[j]), toVec(xi0));
            const double rs = atom.radius[i] + atom.radius[j];
            if (dot(d, d) < rs*rs)
            {
                // one entry per partner id (periodic images are not expected here)
                bool seen = false;
                for (const int k : js) seen = seen || atom.tag[k] == atom.tag[j];
                if (!seen) js.push_back(j);
            }
        }
    }
}


void CollisionRecorder::evaluate(long step)
{
    const LAMMPS_NS::Atom& atom = *lmp_->atom;
    refresh();
    double** st = stateArray(stateId);
    const bool everywhere = settings_.collisionDistance < 0;

    // Candidates: particles with open contacts or within reach of the region
    // (the exact test, on the superset kept since the last re-neighbouring)
    std::vector<int>& candidates = candidatesNow_;
    candidates.clear();
    for (const int i : candidates_)
    {
        if (isOpen(st[i]) || inReach(i, 0.0)) candidates.push_back(i);
    }
    if (candidates.empty()) return;

    std::vector<int> js;
    for (const int i : candidates)
    {
        partnersOf(i, js);
        double* slots = st[i];

        // Close contacts that ended
        for (int s = 0; s < maxOpen; ++s)
        {
            double* slot = slots + s*Slot::size;
            const int tagJ = int(std::lround(slot[Slot::partner]));
            if (tagJ <= 0) continue;
            bool still = false;
            for (const int j : js) still = still || atom.tag[j] == tagJ;
            if (still) continue;
            const auto found = tagToIndex_.find(tagJ);
            emit(table_, i, found == tagToIndex_.end() ? -1 : found->second, step, slot, found != tagToIndex_.end());
            for (int k = 0; k < Slot::size; ++k) slot[k] = 0;
        }

        // Open new contacts
        for (const int j : js)
        {
            bool known = false;
            int freeSlot = -1;
            for (int s = 0; s < maxOpen; ++s)
            {
                const double p = slots[s*Slot::size + Slot::partner];
                known = known || std::lround(p) == atom.tag[j];
                if (p < 0.5 && freeSlot < 0) freeSlot = s;
            }
            if (known) continue;
            const double mid[3] =
            {
                0.5*(atom.x[i][0] + atom.x[j][0]), 0.5*(atom.x[i][1] + atom.x[j][1]),
                0.5*(atom.x[i][2] + atom.x[j][2])
            };
            if (!everywhere && distanceToTarget(settings_, mid) > settings_.collisionDistance) continue;
            if (freeSlot < 0)
            {
                ++dropped_;
                continue;
            }
            double* slot = slots + freeSlot*Slot::size;
            slot[Slot::partner] = atom.tag[j];
            slot[Slot::stepOn] = double(step);
            const Vec3 d = sub(toVec(atom.x[j]), toVec(atom.x[i]));
            const Vec3 nij = scale(d, 1.0/norm(d));
            for (int c = 0; c < 3; ++c)
            {
                slot[Slot::xi + c] = atom.x[i][c];
                slot[Slot::xj + c] = atom.x[j][c];
                slot[Slot::vi + c] = atom.v[i][c];
                slot[Slot::vj + c] = atom.v[j][c];
                slot[Slot::wi + c] = atom.omega[i][c];
                slot[Slot::wj + c] = atom.omega[j][c];
                slot[Slot::n + c] = nij[c];
            }
            slot[Slot::layerJ] = atom.type[j];
        }
    }
}


void CollisionRecorder::emit
(
    EventTable& out,
    int i,
    int j,
    long step,
    const double* slot,
    bool complete
) const
{
    const LAMMPS_NS::Atom& atom = *lmp_->atom;
    const long on = long(slot[Slot::stepOn]);
    // Partner gone (deleted): its end state is unknown, the onset state stands in
    const double* vjOut = j >= 0 ? atom.v[j] : slot + Slot::vj;
    const double* wjOut = j >= 0 ? atom.omega[j] : slot + Slot::wj;

    const Vec3 n = toVec(slot + Slot::n);
    const Vec3 dvIn = sub(toVec(slot + Slot::vi), toVec(slot + Slot::vj));
    Vec3 nEnd = n;
    if (j >= 0)
    {
        const Vec3 d = sub(toVec(atom.x[j]), toVec(atom.x[i]));
        nEnd = scale(d, 1.0/norm(d));
    }
    const Vec3 dvOut = sub(toVec(atom.v[i]), toVec(vjOut));

    std::vector<double> row =
    {
        double(atom.tag[i]), slot[Slot::partner], layerCode(i), slot[Slot::layerJ], timeAt(on), timeAt(step)
    };
    auto put = [&row](const double* p) { row.insert(row.end(), p, p + 3); };
    put(slot + Slot::xi);
    put(slot + Slot::xj);
    put(slot + Slot::vi);
    put(slot + Slot::vj);
    put(atom.v[i]);
    put(vjOut);
    put(slot + Slot::wi);
    put(slot + Slot::wj);
    put(atom.omega[i]);
    put(wjOut);
    put(slot + Slot::n);
    row.push_back(dot(dvIn, n));
    row.push_back(dot(dvOut, nEnd));
    row.push_back(double(on));
    row.push_back(double(step));
    row.push_back(complete ? 1.0 : 0.0);
    out.append(row);
}


long CollisionRecorder::finish(MPI_Comm comm, long step)
{
    EventTable all(table_);
    const LAMMPS_NS::Atom& atom = *lmp_->atom;
    double** st = stateArray(stateId);
    bool anyOpen = false;
    for (int i = 0; i < atom.nlocal && !anyOpen; ++i)
    {
        for (int s = 0; s < maxOpen; ++s) anyOpen = anyOpen || st[i][s*Slot::size + Slot::partner] > 0.5;
    }
    if (anyOpen) buildIndex(0.0);
    order_ = AtomOrder();  // the index now has drift-free bins
    for (int i = 0; i < atom.nlocal && anyOpen; ++i)
    {
        for (int s = 0; s < maxOpen; ++s)
        {
            const double* slot = st[i] + s*Slot::size;
            const int tagJ = int(std::lround(slot[Slot::partner]));
            if (tagJ <= 0) continue;
            const auto found = tagToIndex_.find(tagJ);
            emit(all, i, found == tagToIndex_.end() ? -1 : found->second, step, slot, false);
        }
    }

    long dropped = 0;
    MPI_Allreduce(&dropped_, &dropped, 1, MPI_LONG, MPI_SUM, comm);
    int rank = 0;
    MPI_Comm_rank(comm, &rank);
    if (dropped > 0 && rank == 0)
    {
        std::cerr << "demCore: collision recorder: " << dropped << " contacts not recorded (more than "
                  << maxOpen << " open contacts on one particle)" << std::endl;
    }
    return all.write(comm, settings_.outputDir, settings_.layerOfType, {});
}

} // End namespace demCore
