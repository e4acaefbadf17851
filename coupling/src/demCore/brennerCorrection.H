/*---------------------------------------------------------------------------*\
    demCore: the DEM side of the CFD-DEM erosion toolkit (plain C++17, MPI, LIGGGHTS)

Class
    demCore::BrennerCorrection

Description
    Brenner's (1961) exact creeping-flow drag on a sphere of radius a moving
    normally towards a plane no-slip wall, as the factor lambda on Stokes'
    6 pi mu a v, in terms of the surface gap delta (the centre is a + delta
    from the wall), alpha = arccosh(1 + delta/a):

        lambda = 4/3 sinh(alpha) sum_{n>=1} n(n+1)/((2n-1)(2n+3)) *
          [ (2 sinh((2n+1) alpha) + (2n+1) sinh(2 alpha))
          / (4 sinh^2((n+1/2) alpha) - (2n+1)^2 sinh^2(alpha)) - 1 ]

    The series is summed once into a table of log(lambda) over log(delta/a)
    from 1e-4 to 1e2 (interpolated linearly; error < 1e-5). Below the table
    the thin-gap expansion of Cox & Brenner (1967) is used,
        lambda = a/delta + (1/5) ln(a/delta) + 0.971,
    which meets the series there within 1e-3; above it the Lorentz far field
    1 + 9/8 a/(a + delta).

SourceFiles
    brennerCorrection.C

\*---------------------------------------------------------------------------*/

#ifndef demCore_brennerCorrection_H
#define demCore_brennerCorrection_H

#include <vector>

namespace demCore
{

class BrennerCorrection
{
public:

    BrennerCorrection();

    //- lambda(delta/a) >= 1 for a surface gap delta > 0 (delta/a is clipped
    //  to 1e-12 from below)
    double operator()(double gapOverRadius) const;

    //- The series itself (no table), for delta/a > 0
    static double series(double gapOverRadius);

private:

    static constexpr double logLow_ = -9.210340371976182;   // ln(1e-4)
    static constexpr double logHigh_ = 4.605170185988092;   // ln(1e2)
    static constexpr int n_ = 600;

    std::vector<double> logLambda_;
};

} // End namespace demCore

#endif
