/*---------------------------------------------------------------------------*\
    CFD-DEM erosion toolkit -- coupling library

Class
    Foam::eddyFluctuation

Description
    The spread of the liquid's velocity fluctuation at a particle, run-time
    selectable by turbulentDispersionCoeffs' fluctuation:

        isotropic    every component with the variance 2k/3 of isotropic
                     turbulence (Gosman & Ioannides 1983), and the RAS
                     model's eddy viscosity
        anisotropic  within the inner layer of a wall the wall-normal and
                     the tangential spreads and the eddy viscosity of the
                     DNS of turbulent channel flow in wall units (u_tau,
                     nu / u_tau) at the particle's y+, blended to the
                     isotropic RAS values through the log layer
                     (docs/model.md, "Turbulent dispersion")

    rms() gives the standard deviation of the wall-normal and of each
    tangential component; eddyViscosity() the wall-normal eddy viscosity
    the Langevin walk's time scale is made of.

SourceFiles
    eddyFluctuation.C

\*---------------------------------------------------------------------------*/

#ifndef eddyFluctuation_H
#define eddyFluctuation_H

#include "fvCFD.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

namespace Foam
{

class eddyFluctuation
{
public:

    TypeName("eddyFluctuation");

    declareRunTimeSelectionTable
    (
        autoPtr,
        eddyFluctuation,
        dictionary,
        (const dictionary& coeffs),
        (coeffs)
    );

    eddyFluctuation() = default;

    static autoPtr<eddyFluctuation> New(const dictionary& coeffs);

    virtual ~eddyFluctuation() = default;

    //- Standard deviations of the wall-normal and of each tangential
    //  component of the fluctuation [m/s] from k [m2/s2], the y+ of the
    //  point and the friction velocity u_tau [m/s] of its wall
    virtual void rms
    (
        const scalar k,
        const scalar yPlus,
        const scalar uTau,
        scalar& normal,
        scalar& tangential
    ) const = 0;

    //- The eddy viscosity of the wall-normal transport [m2/s] from the RAS
    //  model's nut, y+, u_tau and the viscosity nu [m2/s]
    virtual scalar eddyViscosity
    (
        const scalar nut,
        const scalar yPlus,
        const scalar uTau,
        const scalar nu
    ) const = 0;

    //- Whether rms() reads the wall distance (y+ and the wall normal)
    virtual bool nearWall() const = 0;
};


namespace eddyFluctuations
{

//- Every component with the variance 2k/3 (Gosman & Ioannides 1983)
class isotropic
:
    public eddyFluctuation
{
public:

    TypeName("isotropic");

    explicit isotropic(const dictionary&) {}

    void rms
    (
        const scalar k,
        const scalar,
        const scalar,
        scalar& normal,
        scalar& tangential
    ) const override
    {
        normal = tangential = std::sqrt(2*max(k, scalar(0))/3);
    }

    scalar eddyViscosity(const scalar nut, const scalar, const scalar, const scalar)
    const override
    {
        return max(nut, scalar(0));
    }

    bool nearWall() const override
    {
        return false;
    }
};


//- The inner layer's turbulence from channel-flow DNS in wall units
class anisotropic
:
    public eddyFluctuation
{
public:

    TypeName("anisotropic");

    explicit anisotropic(const dictionary&) {}

    //- The weight of the DNS's wall units at y+ (1 in the inner layer, 0
    //  beyond the blend, docs/model.md)
    static scalar dnsWeight(const scalar yPlus);

    //- The DNS's wall-normal and tangential rms in wall units at y+
    static void dnsRms(const scalar yPlus, scalar& normal, scalar& tangential);

    //- The DNS's eddy viscosity -<u'v'> / (dU/dy) in wall units at y+
    static scalar dnsEddyViscosity(const scalar yPlus);

    void rms
    (
        const scalar k,
        const scalar yPlus,
        const scalar uTau,
        scalar& normal,
        scalar& tangential
    ) const override;

    scalar eddyViscosity
    (
        const scalar nut,
        const scalar yPlus,
        const scalar uTau,
        const scalar nu
    ) const override;

    bool nearWall() const override
    {
        return true;
    }
};

} // End namespace eddyFluctuations
} // End namespace Foam

#endif
