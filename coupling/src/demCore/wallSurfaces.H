/*---------------------------------------------------------------------------*\
    demCore: the DEM side of the CFD-DEM erosion toolkit (plain C++17, MPI, LIGGGHTS)

Class
    demCore::WallSurfaces

Description
    The walls as the wet-contact model sees them: the triangles of the same
    ASCII STL files the wall fix reads (metres), one surface per file, binned
    on a uniform grid so that the surfaces near a point are found in O(1).
    candidates() lists the triangles within reach of a point (a particle's
    list, kept while it moves less than the list's margin); nearest() gives,
    for each surface within reach among them, its closest point; where two surfaces meet at an edge the particle sees through the
    same point (a convex edge: the same point on both), only one is kept, so
    the liquid film between a particle and the wall is counted once.

SourceFiles
    wallSurfaces.C

\*---------------------------------------------------------------------------*/

#ifndef demCore_wallSurfaces_H
#define demCore_wallSurfaces_H

#include <array>
#include <string>
#include <unordered_map>
#include <vector>

namespace demCore
{

class WallSurfaces
{
public:

    struct Nearest
    {
        int surface;
        std::array<double, 3> point;    // the closest wall point
        double distance;                // from the query point
    };

    //- Read the STL files (throws std::runtime_error naming a file that is
    //  missing or holds no triangle)
    explicit WallSurfaces(const std::vector<std::string>& files);

    //- Bin the triangles for queries up to reach from a point
    void bin(double reach);

    //- The reach the bins were made for (0: not binned)
    double reach() const { return reach_; }

    //- The triangles within reach (<= the binned reach) of x
    void candidates(const double* x, double reach, std::vector<int>& out) const;

    //- The closest point of each surface within reach of x among the given
    //  triangles, one per distinct contact direction (nearest first)
    void nearest
    (
        const double* x,
        const std::vector<int>& triangles,
        double reach,
        std::vector<Nearest>& out
    ) const;

    int nTriangles() const { return int(tri_.size()); }

private:

    struct Triangle
    {
        std::array<double, 3> a, b, c;
        int surface;
    };

    std::vector<Triangle> tri_;
    double reach_ = 0;
    double cell_ = 0;
    std::unordered_map<long long, std::vector<int>> bins_;
};

} // End namespace demCore

#endif
