#include "particleVtkWriter.H"

#include <cstdio>

#include "eventTable.H"

namespace demCore
{

void writeParticlesVtk
(
    const std::string& path,
    double time,
    const std::vector<double>& x,
    const std::vector<double>& v,
    const std::vector<double>& r,
    const std::vector<int>& type
)
{
    std::vector<std::size_t> present;
    for (std::size_t t = 0; t < r.size(); ++t)
    {
        if (r[t] > 0) present.push_back(t);
    }
    const std::size_t n = present.size();
    std::string s;
    char buf[160];
    std::snprintf(buf, sizeof(buf), "# vtk DataFile Version 3.0\nparticles t = %.9g s\nASCII\nDATASET POLYDATA\n", time);
    s += buf;
    std::snprintf(buf, sizeof(buf), "POINTS %zu double\n", n);
    s += buf;
    for (const std::size_t t : present)
    {
        std::snprintf(buf, sizeof(buf), "%.12g %.12g %.12g\n", x[3*t], x[3*t + 1], x[3*t + 2]);
        s += buf;
    }
    std::snprintf(buf, sizeof(buf), "VERTICES %zu %zu\n", n, 2*n);
    s += buf;
    for (std::size_t k = 0; k < n; ++k)
    {
        std::snprintf(buf, sizeof(buf), "1 %zu\n", k);
        s += buf;
    }
    std::snprintf(buf, sizeof(buf), "POINT_DATA %zu\nSCALARS id int 1\nLOOKUP_TABLE default\n", n);
    s += buf;
    for (const std::size_t t : present) s += std::to_string(t + 1) + "\n";
    s += "SCALARS atomType int 1\nLOOKUP_TABLE default\n";
    for (const std::size_t t : present) s += std::to_string(t < type.size() ? type[t] : 0) + "\n";
    s += "SCALARS radius double 1\nLOOKUP_TABLE default\n";
    for (const std::size_t t : present)
    {
        std::snprintf(buf, sizeof(buf), "%.9g\n", r[t]);
        s += buf;
    }
    s += "VECTORS velocity double\n";
    for (const std::size_t t : present)
    {
        std::snprintf(buf, sizeof(buf), "%.12g %.12g %.12g\n", v[3*t], v[3*t + 1], v[3*t + 2]);
        s += buf;
    }
    writeFileAtomically(path, s);
}

} // End namespace demCore
