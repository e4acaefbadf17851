#include "lubrication.H"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "lammps.h"
#include "atom.h"
#include "comm.h"
#include "modify.h"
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


namespace
{

long long cellKey(long long i, long long j, long long k)
{
    const long long off = 1LL << 20;
    return ((i + off) << 42) | ((j + off) << 21) | (k + off);
}

} // End anonymous namespace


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
    const double delta = std::max(gap, settings_.roughness);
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
    return w*(lambda_(std::max(gap, settings_.roughness)/radius) - 1.0);
}


double Lubrication::pairCoefficient(double gap, double reducedRadius) const
{
    if (gap <= 0) return 0;
    const double w = fade(gap, settings_.outerCutoff*reducedRadius);
    if (w == 0) return 0;
    return w*reducedRadius/std::max(gap, settings_.roughness);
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
    wallForces(nLocal, fExt, count);
    if (settings_.pairs) pairForces(nLocal, fExt, count);
}


void Lubrication::wallForces(int nLocal, double** fExt, bool count)
{
    const LAMMPS_NS::Atom& atom = *lmp_->atom;
    double rmax = 0;
    for (int i = 0; i < nLocal; ++i) rmax = std::max(rmax, atom.radius[i]);
    if (rmax > binnedRadius_)
    {
        // a margin so that a slightly larger particle does not re-bin
        binnedRadius_ = 1.25*rmax;
        walls_.bin(binnedRadius_*(1 + 2*settings_.outerCutoff));
    }

    const double dt = lmp_->update->dt;
    std::vector<WallSurfaces::Nearest> films;
    for (int i = 0; i < nLocal; ++i)
    {
        const double a = atom.radius[i];
        walls_.nearest(atom.x[i], films);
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
    const int nAll = nLocal + atom.nghost;
    double rmax = 0;
    for (int i = 0; i < nAll; ++i) rmax = std::max(rmax, atom.radius[i]);
    if (rmax <= 0) return;
    // the farthest pair film: centres 2 a + 2 outerCutoff a*, a* <= a/2
    const double h = rmax*(2 + settings_.outerCutoff);
    auto cellOf = [&](const double* x, long long c[3])
    {
        for (int d = 0; d < 3; ++d) c[d] = (long long)std::floor(x[d]/h);
    };
    // rebuilt every step: the cells the particles occupy now (the release moves through the pipe)
    cells_.clear();
    for (int i = 0; i < nAll; ++i)
    {
        long long c[3];
        cellOf(atom.x[i], c);
        cells_[cellKey(c[0], c[1], c[2])].push_back(i);
    }

    const double dt = lmp_->update->dt;
    for (int i = 0; i < nLocal; ++i)
    {
        long long c[3];
        cellOf(atom.x[i], c);
        for (long long di = -1; di <= 1; ++di)
        for (long long dj = -1; dj <= 1; ++dj)
        for (long long dk = -1; dk <= 1; ++dk)
        {
            const auto it = cells_.find(cellKey(c[0] + di, c[1] + dj, c[2] + dk));
            if (it == cells_.end()) continue;
            for (const int j : it->second)
            {
                if (j == i || (j < nLocal && j < i)) continue;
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
