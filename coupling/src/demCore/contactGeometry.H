/*---------------------------------------------------------------------------*\
    demCore: the DEM side of the CFD-DEM erosion toolkit (plain C++17, MPI, LIGGGHTS)

Description
    Small geometric helpers of the recorders and the wet-contact model: the
    closest point of a triangle to a point, the key of a grid cell, and the
    distance of a point from the target (the reducing
    wall: the annulus z = targetZ, targetRInner <= r <= targetROuter).

\*---------------------------------------------------------------------------*/

#ifndef demCore_contactGeometry_H
#define demCore_contactGeometry_H

#include <algorithm>
#include <array>
#include <cmath>

#include "recorderSettings.H"

namespace demCore
{

using Vec3 = std::array<double, 3>;

inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 scale(const Vec3& a, double s) { return {a[0]*s, a[1]*s, a[2]*s}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0]*b[0] + a[1]*b[1] + a[2]*b[2]; }
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 toVec(const double* p) { return {p[0], p[1], p[2]}; }

//- Closest point of triangle (a, b, c) to p (Voronoi regions of the vertices,
//  edges and face)
inline Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
    const Vec3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
    const double d1 = dot(ab, ap), d2 = dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return a;

    const Vec3 bp = sub(p, b);
    const double d3 = dot(ab, bp), d4 = dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return b;

    const double vc = d1*d4 - d3*d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return add(a, scale(ab, d1/(d1 - d3)));

    const Vec3 cp = sub(p, c);
    const double d5 = dot(ab, cp), d6 = dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return c;

    const double vb = d5*d2 - d1*d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return add(a, scale(ac, d2/(d2 - d6)));

    const double va = d3*d6 - d5*d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    {
        return add(b, scale(sub(c, b), (d4 - d3)/((d4 - d3) + (d5 - d6))));
    }

    const double denom = 1.0/(va + vb + vc);
    return add(a, add(scale(ab, vb*denom), scale(ac, vc*denom)));
}

//- The key of grid cell (i, j, k) in a hash map of cells: 21 bits per index
//  (+-1e6 cells around the origin)
inline long long gridCellKey(long long i, long long j, long long k)
{
    const long long off = 1LL << 20;
    return ((i + off) << 42) | ((j + off) << 21) | (k + off);
}

//- Distance of point x from the target annulus
inline double distanceToTarget(const RecorderSettings& s, const double* x)
{
    const double r = std::hypot(x[0], x[1]);
    const double dr = std::max({0.0, s.targetRInner - r, r - s.targetROuter});
    return std::hypot(x[2] - s.targetZ, dr);
}

} // End namespace demCore

#endif
