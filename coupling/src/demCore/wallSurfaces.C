#include "wallSurfaces.H"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "contactGeometry.H"

namespace demCore
{

namespace
{

// two contacts whose directions differ by less than this are the same film
// (the closest points of two surfaces meeting at a convex edge coincide)
const double sameDirectionCos = std::cos(30.0*M_PI/180.0);

} // End anonymous namespace


WallSurfaces::WallSurfaces(const std::vector<std::string>& files)
{
    for (std::size_t s = 0; s < files.size(); ++s)
    {
        std::ifstream in(files[s]);
        if (!in.good())
        {
            throw std::runtime_error("wall STL " + files[s] + " not found");
        }
        std::string word;
        std::vector<std::array<double, 3>> vertices;
        const std::size_t before = tri_.size();
        while (in >> word)
        {
            if (word != "vertex") continue;
            std::array<double, 3> v;
            if (!(in >> v[0] >> v[1] >> v[2]))
            {
                throw std::runtime_error("wall STL " + files[s] + ": a vertex without three coordinates");
            }
            vertices.push_back(v);
            if (vertices.size() == 3)
            {
                tri_.push_back({vertices[0], vertices[1], vertices[2], int(s)});
                vertices.clear();
            }
        }
        if (tri_.size() == before)
        {
            throw std::runtime_error("wall STL " + files[s] + " holds no triangle (an ASCII STL is expected)");
        }
    }
}


void WallSurfaces::bin(double reach)
{
    if (!(reach > 0))
    {
        throw std::runtime_error("WallSurfaces::bin: the reach must be > 0");
    }
    reach_ = reach;
    cell_ = reach;
    bins_.clear();
    for (int t = 0; t < int(tri_.size()); ++t)
    {
        const Triangle& T = tri_[t];
        long long lo[3], hi[3];
        for (int d = 0; d < 3; ++d)
        {
            const double mn = std::min({T.a[d], T.b[d], T.c[d]}) - reach;
            const double mx = std::max({T.a[d], T.b[d], T.c[d]}) + reach;
            lo[d] = (long long)std::floor(mn/cell_);
            hi[d] = (long long)std::floor(mx/cell_);
        }
        for (long long i = lo[0]; i <= hi[0]; ++i)
            for (long long j = lo[1]; j <= hi[1]; ++j)
                for (long long k = lo[2]; k <= hi[2]; ++k)
                    bins_[gridCellKey(i, j, k)].push_back(t);
    }
}


void WallSurfaces::candidates(const double* x, double reach, std::vector<int>& out) const
{
    out.clear();
    if (reach_ <= 0) return;
    const auto it = bins_.find
    (
        gridCellKey
        (
            (long long)std::floor(x[0]/cell_),
            (long long)std::floor(x[1]/cell_),
            (long long)std::floor(x[2]/cell_)
        )
    );
    if (it == bins_.end()) return;
    const Vec3 p = toVec(x);
    for (const int t : it->second)
    {
        const Triangle& T = tri_[t];
        if (norm(sub(p, closestPointOnTriangle(p, T.a, T.b, T.c))) <= reach) out.push_back(t);
    }
}


void WallSurfaces::nearest
(
    const double* x,
    const std::vector<int>& triangles,
    double reach,
    std::vector<Nearest>& out
) const
{
    out.clear();
    // the closest point of each surface
    std::vector<Nearest> best;
    const Vec3 p = toVec(x);
    for (const int t : triangles)
    {
        const Triangle& T = tri_[t];
        const Vec3 q = closestPointOnTriangle(p, T.a, T.b, T.c);
        const double dist = norm(sub(p, q));
        if (dist > reach) continue;
        auto b = std::find_if(best.begin(), best.end(), [&](const Nearest& n) { return n.surface == T.surface; });
        if (b == best.end()) best.push_back({T.surface, q, dist});
        else if (dist < b->distance) *b = {T.surface, q, dist};
    }
    std::sort(best.begin(), best.end(), [](const Nearest& l, const Nearest& r) { return l.distance < r.distance; });

    // one film per direction
    for (const Nearest& n : best)
    {
        const Vec3 dir = sub(p, n.point);
        bool same = false;
        for (const Nearest& kept : out)
        {
            const Vec3 keptDir = sub(p, kept.point);
            const double c = dot(dir, keptDir)/std::max(norm(dir)*norm(keptDir), 1e-300);
            if (c > sameDirectionCos) same = true;
        }
        if (!same) out.push_back(n);
    }
}

} // End namespace demCore
