#include "brennerCorrection.H"

#include <algorithm>
#include <cmath>

namespace demCore
{

double BrennerCorrection::series(double gapOverRadius)
{
    const double alpha = std::acosh(1.0 + gapOverRadius);
    const double s1 = std::sinh(alpha), s2 = std::sinh(2*alpha);
    double total = 0;
    // the terms fall off as exp(-(2n+1) alpha) once (2n+1) alpha >> 1
    const int limit = std::max(50, int(60.0/alpha));
    for (int n = 1; n <= limit; ++n)
    {
        const double k = 2.0*n + 1.0;
        const double sh = std::sinh(0.5*k*alpha);
        const double ratio = (2*std::sinh(k*alpha) + k*s2)/(4*sh*sh - k*k*s1*s1);
        const double term = n*(n + 1.0)/((2.0*n - 1.0)*(2.0*n + 3.0))*(ratio - 1.0);
        total += term;
        if (std::abs(term) < 1e-14*std::abs(total)) break;
    }
    return 4.0/3.0*s1*total;
}


BrennerCorrection::BrennerCorrection()
:
    logLambda_(n_ + 1)
{
    for (int k = 0; k <= n_; ++k)
    {
        const double logGap = logLow_ + (logHigh_ - logLow_)*k/n_;
        logLambda_[k] = std::log(series(std::exp(logGap)));
    }
}


double BrennerCorrection::operator()(double gapOverRadius) const
{
    const double x = std::max(gapOverRadius, 1e-12);
    const double logGap = std::log(x);
    if (logGap < logLow_)
    {
        return 1.0/x + 0.2*std::log(1.0/x) + 0.971;
    }
    if (logGap >= logHigh_)
    {
        return 1.0 + 9.0/8.0/(1.0 + x);
    }
    const double u = (logGap - logLow_)/(logHigh_ - logLow_)*n_;
    const int k = std::min(int(u), n_ - 1);
    const double f = u - k;
    return std::exp((1 - f)*logLambda_[k] + f*logLambda_[k + 1]);
}

} // End namespace demCore
