#include "lubrication.H"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <unordered_map>

#include "contactGeometry.H"

#include "lammps.h"
#include "atom.h"
#include "comm.h"
#include "neighbor.h"
#include "update.h"

namespace demCore
{

static const WetContactModel::Add addLubrication
(
    "lubrication",
    [](LAMMPS_NS::LAMMPS* lmp, MPI_Comm comm, const WetContactSettings& s)
    {
        return std::unique_ptr<WetContactModel>(new Lubrication(lmp, comm, s));
    }
);


Lubrication::Lubrication(LAMMPS_NS::LAMMPS* lmp, MPI_Comm comm, const WetContactSettings& settings)
:
    WetContactModel(lmp, comm, settings),
    walls_(settings.wallFiles)
{}


double Lubrication::fade(double gap, double full) const
{
    if (gap <= full) return 1.0;
    if (gap >= 2*full) return 0.0;
    return (2*full - gap)/full;
}


double Lubrication::filmViscosity(double vn, double gap, double radius) const
{
    if (!(settings_.powerLawK > 0)) return settings_.viscosity;
    const double delta = filmGap(gap);
    // (27/16) sqrt(2/3) = 1.37783...: the largest wall shear rate of the squeeze film
    const double rate = 1.3778379803155376*std::abs(vn)*std::sqrt(radius/delta)/delta;
    const double mu = rate > 0 ? settings_.powerLawK*std::pow(rate, settings_.powerLawN - 1) : settings_.viscosityMax;
    return std::min(std::max(mu, settings_.viscosityMin), settings_.viscosityMax);
}


double Lubrication::wallCoefficient(double gap, double radius) const
{
    if (gap <= 0) return 0;
    const double w = fade(gap, settings_.outerCutoff*radius);
    if (w == 0) return 0;
    return w*(lambda_(filmGap(gap)/radius) - 1.0);
}


double Lubrication::pairCoefficient(double gap, double reducedRadius) const
{
    if (gap <= 0) return 0;
    const double w = fade(gap, settings_.outerCutoff*reducedRadius);
    if (w == 0) return 0;
    return w*reducedRadius/filmGap(gap);
}


void Lubrication::checkGhostCutoff(double maxRadius) const
{
    const LAMMPS_NS::Comm& comm = *lmp_->comm;
    if (comm.nprocs == 1 || !settings_.pairs) return;
    const double needed = maxRadius*(2 + settings_.outerCutoff) + lmp_->neighbor->skin;
    const double have = std::max(comm.cutghostuser, lmp_->neighbor->cutneighmax);
    if (have < needed*(1 - 1e-9))
    {
        char msg[400];
        std::snprintf
        (
            msg, sizeof(msg),
            "wet contacts between particles on %d ranks need a ghost cut-off of %.6g m (2 a + 2 outerCutoff a* + "
            "skin); the DEM input gives %.6g m: set 'communicate single vel yes cutoff %.6g'",
            comm.nprocs, needed, have, needed
        );
        throw std::runtime_error(msg);
    }
}


void Lubrication::addForces(long step, int nLocal, double** fExt)
{
    // totals once per step (a run's set-up evaluates its first step again)
    const bool count = step > lastStep_;
    lastStep_ = std::max(lastStep_, step);
    if (!checkedGhosts_)
    {
        double rmax = 0;
        for (int i = 0; i < nLocal; ++i) rmax = std::max(rmax, lmp_->atom->radius[i]);
        MPI_Allreduce(MPI_IN_PLACE, &rmax, 1, MPI_DOUBLE, MPI_MAX, comm_);
        if (rmax > 0)
        {
            checkGhostCutoff(rmax);
            checkedGhosts_ = true;
        }
    }
    if (!listsCurrent(nLocal)) buildLists(nLocal);
    wallForces(nLocal, fExt, count);
    if (settings_.pairs) pairForces(nLocal, fExt, count);
}


bool Lubrication::listsCurrent(int nLocal) const
{
    const LAMMPS_NS::Atom& atom = *lmp_->atom;
    if (lists_.order != AtomOrder::of(lmp_) || lists_.walls.size() != std::size_t(nLocal)) return false;
    const int nAll = nLocal + atom.nghost;
    const double limit = 0.25*lists_.margin*lists_.margin;
    for (int i = 0; i < nAll; ++i)
    {
        const double* x = atom.x[i];
        const double* x0 = &lists_.x0[3*std::size_t(i)];
        const double dx = x[0] - x0[0], dy = x[1] - x0[1], dz = x[2] - x0[2];
        if (dx*dx + dy*dy + dz*dz > limit) return false;
    }
    return true;
}


void Lubrication::buildLists(int nLocal)
{
    const LAMMPS_NS::Atom& atom = *lmp_->atom;
    const int nAll = nLocal + atom.nghost;
    double rmax = 0;
    for (int i = 0; i < nAll; ++i) rmax = std::max(rmax, atom.radius[i]);
    lists_.order = AtomOrder::of(lmp_);
    lists_.margin = rmax;
    lists_.x0.resize(3*std::size_t(nAll));
    for (int i = 0; i < nAll; ++i)
    {
        for (int d = 0; d < 3; ++d) lists_.x0[3*std::size_t(i) + d] = atom.x[i][d];
    }

    // walls: a particle's film reaches a (1 + 2 outerCutoff) from its centre
    if (rmax > binnedRadius_)
    {
        // a margin so that a slightly larger particle does not re-bin
        binnedRadius_ = 1.25*rmax;
        walls_.bin(binnedRadius_*(1 + 2*settings_.outerCutoff) + binnedRadius_);
    }
    lists_.walls.resize(std::size_t(nLocal));
    for (int i = 0; i < nLocal; ++i)
    {
        walls_.candidates(atom.x[i], atom.radius[i]*(1 + 2*settings_.outerCutoff) + lists_.margin, lists_.walls[i]);
    }

    // pairs (i local; j local with j > i, or a ghost): centres within a_i + a_j + 2 outerCutoff a* + margin
    lists_.pairs.clear();
    if (!settings_.pairs || rmax <= 0) return;
    const double h = rmax*(2 + settings_.outerCutoff) + lists_.margin;
    std::unordered_map<long long, std::vector<int>> cells;
    cells.reserve(2*std::size_t(nAll));
    auto cellOf = [&](const double* x, long long c[3])
    {
        for (int d = 0; d < 3; ++d) c[d] = (long long)std::floor(x[d]/h);
    };
    for (int i = 0; i < nAll; ++i)
    {
        long long c[3];
        cellOf(atom.x[i], c);
        cells[gridCellKey(c[0], c[1], c[2])].push_back(i);
    }
    for (int i = 0; i < nLocal; ++i)
    {
        long long c[3];
        cellOf(atom.x[i], c);
        for (long long di = -1; di <= 1; ++di)
        for (long long dj = -1; dj <= 1; ++dj)
        for (long long dk = -1; dk <= 1; ++dk)
        {
            const auto it = cells.find(gridCellKey(c[0] + di, c[1] + dj, c[2] + dk));
            if (it == cells.end()) continue;
            for (const int j : it->second)
            {
                if (j == i || (j < nLocal && j < i)) continue;
                const double ai = atom.radius[i], aj = atom.radius[j];
                const double reach = ai + aj + 2*settings_.outerCutoff*ai*aj/(ai + aj) + lists_.margin;
                double r2 = 0;
                for (int d = 0; d < 3; ++d) r2 += (atom.x[i][d] - atom.x[j][d])*(atom.x[i][d] - atom.x[j][d]);
                if (r2 <= reach*reach) lists_.pairs.emplace_back(i, j);
            }
        }
    }
}


void Lubrication::wallForces(int nLocal, double** fExt, bool count)
{
    const LAMMPS_NS::Atom& atom = *lmp_->atom;
    const double dt = lmp_->update->dt;
    std::vector<WallSurfaces::Nearest> films;
    for (int i = 0; i < nLocal; ++i)
    {
        const double a = atom.radius[i];
        if (lists_.walls[i].empty()) continue;
        walls_.nearest(atom.x[i], lists_.walls[i], a*(1 + 2*settings_.outerCutoff), films);
        for (const WallSurfaces::Nearest& f : films)
        {
            const double gap = f.distance - a;
            const double coef = wallCoefficient(gap, a);
            if (coef == 0) continue;
            double n[3];
            for (int d = 0; d < 3; ++d) n[d] = (atom.x[i][d] - f.point[d])/f.distance;
            // the normal velocity at the end of the step under the other forces, then implicit in the film
            const double m = atom.rmass[i];
            double un = 0;
            for (int d = 0; d < 3; ++d) un += (atom.v[i][d] + dt*atom.f[i][d]/m)*n[d];
            const double vn = atom.v[i][0]*n[0] + atom.v[i][1]*n[1] + atom.v[i][2]*n[2];
            const double c = 6*M_PI*filmViscosity(un, gap, a)*a*coef;
            const double F = -c*un/(1 + c*dt/m);
            for (int d = 0; d < 3; ++d) fExt[i][d] += F*n[d];
            if (count)
            {
                wallWork_ += F*vn*dt;
                for (int d = 0; d < 3; ++d) wallImpulse_[d] -= F*n[d]*dt;
                ++wallFilmSteps_;
            }
        }
    }
}


void Lubrication::pairForces(int nLocal, double** fExt, bool count)
{
    const LAMMPS_NS::Atom& atom = *lmp_->atom;
    const double dt = lmp_->update->dt;
    for (const auto& [i, j] : lists_.pairs)
    {
        // the same arithmetic on both atoms' ranks: order by id
        const bool iFirst = atom.tag[i] < atom.tag[j];
        const int p = iFirst ? i : j, q = iFirst ? j : i;
        double dx[3];
        for (int d = 0; d < 3; ++d) dx[d] = atom.x[p][d] - atom.x[q][d];
        const double dist = std::sqrt(dx[0]*dx[0] + dx[1]*dx[1] + dx[2]*dx[2]);
        const double ap = atom.radius[p], aq = atom.radius[q];
        const double aStar = ap*aq/(ap + aq);
        const double coef = pairCoefficient(dist - ap - aq, aStar);
        if (coef == 0) continue;
        const double mp = atom.rmass[p], mq = atom.rmass[q];
        double n[3], vn = 0, un = 0;
        for (int d = 0; d < 3; ++d)
        {
            n[d] = dx[d]/dist;
            vn += (atom.v[p][d] - atom.v[q][d])*n[d];
            un += (atom.v[p][d] + dt*atom.f[p][d]/mp - atom.v[q][d] - dt*atom.f[q][d]/mq)*n[d];
        }
        const double mStar = mp*mq/(mp + mq);
        const double c = 6*M_PI*filmViscosity(un, dist - ap - aq, aStar)*aStar*coef;
        const double F = -c*un/(1 + c*dt/mStar);   // on p along n, on q against it
        if (p < nLocal) for (int d = 0; d < 3; ++d) fExt[p][d] += F*n[d];
        if (q < nLocal) for (int d = 0; d < 3; ++d) fExt[q][d] -= F*n[d];
        if (count)
        {
            const bool both = p < nLocal && q < nLocal;
            pairWork_ += (both ? 1.0 : 0.5)*F*vn*dt;
            if (p < nLocal) ++pairFilmSteps_;
        }
    }
}


void Lubrication::finish(const std::string& outputDir)
{
    double sums[5] = {wallWork_, pairWork_, wallImpulse_[0], wallImpulse_[1], wallImpulse_[2]};
    long counts[2] = {wallFilmSteps_, pairFilmSteps_};
    int rank = 0;
    MPI_Comm_rank(comm_, &rank);
    MPI_Reduce(rank == 0 ? MPI_IN_PLACE : sums, sums, 5, MPI_DOUBLE, MPI_SUM, 0, comm_);
    MPI_Reduce(rank == 0 ? MPI_IN_PLACE : counts, counts, 2, MPI_LONG, MPI_SUM, 0, comm_);
    if (rank != 0) return;
    const std::string path = outputDir + "/wetContacts.json";
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp);
        char buf[800];
        std::snprintf
        (
            buf, sizeof(buf),
            "{\n  \"model\": \"lubrication\",\n  \"viscosity_Pa_s\": %.17g,\n  \"roughness_m\": %.17g,\n"
            "  \"outer_cutoff_radii\": %.17g,\n  \"pairs\": %s,\n  \"wall_film_particle_steps\": %ld,\n"
            "  \"pair_film_steps\": %ld,\n  \"wall_film_work_J\": %.17g,\n  \"pair_film_work_J\": %.17g,\n"
            "  \"wall_film_impulse_on_walls_Ns\": [%.17g, %.17g, %.17g]\n}\n",
            settings_.viscosity, settings_.roughness, settings_.outerCutoff, settings_.pairs ? "true" : "false",
            counts[0], counts[1], sums[0], sums[1], sums[2], sums[3], sums[4]
        );
        out << buf;
        if (!out.good()) throw std::runtime_error("cannot write " + tmp);
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot write " + path);
}

} // End namespace demCore
