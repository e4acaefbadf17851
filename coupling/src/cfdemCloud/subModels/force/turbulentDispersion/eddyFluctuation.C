#include "eddyFluctuation.H"
#include "FlatOutput.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(eddyFluctuation, 0);
    defineRunTimeSelectionTable(eddyFluctuation, dictionary);

namespace eddyFluctuations
{
    defineTypeNameAndDebug(isotropic, 0);
    addToRunTimeSelectionTable(eddyFluctuation, isotropic, dictionary);
    defineTypeNameAndDebug(anisotropic, 0);
    addToRunTimeSelectionTable(eddyFluctuation, anisotropic, dictionary);
}
}


Foam::autoPtr<Foam::eddyFluctuation> Foam::eddyFluctuation::New
(
    const dictionary& coeffs
)
{
    const word name(coeffs.get<word>("fluctuation"));
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(name);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(coeffs)
            << "turbulentDispersionCoeffs: unknown fluctuation " << name
            << "; allowed: "
            << flatOutput(dictionaryConstructorTablePtr_->sortedToc())
            << exit(FatalIOError);
    }
    return autoPtr<eddyFluctuation>(cstrIter()(coeffs));
}


namespace
{
    // The inner layer of the DNS of turbulent channel flow at Re_tau = 550
    // (del Alamo, Jimenez, Zandonade & Moser 2004, J. Fluid Mech. 500, 135;
    // the profiles of Hoyas & Jimenez 2008, Phys. Fluids 20, 101511, file
    // Re550.prof), in wall units: every one of its 41 points from the wall
    // to y+ = 68 of the wall-normal rms v'+, the rms of each tangential
    // component sqrt((u'+^2 + w'+^2)/2) and the eddy viscosity
    // nu_t+ = -<u'v'>+ / (dU+/dy+) (dU+/dy+ by central differences of the
    // file's U+); read linearly in ln y+, and below the first point by the
    // wall limits v' ~ y^2, u', w' ~ y, nu_t ~ y^3
    const Foam::scalar yPlusDns[] =
    {
        0.0411589, 0.164701, 0.370463, 0.658575, 1.02891, 1.48139,
        2.01604, 2.63267, 3.33129, 4.11172, 4.97387, 5.91762,
        6.94278, 8.04928, 9.23686, 10.5054, 11.8547, 13.2846,
        14.7948, 16.3851, 18.0552, 19.805, 21.6341, 23.5424,
        25.5294, 27.5949, 29.7386, 31.9601, 34.2592, 36.6354,
        39.0885, 41.618, 44.2236, 46.9049, 49.6614, 52.4928,
        55.3986, 58.3784, 61.4318, 64.5582, 67.7573
    };
    const Foam::scalar normalDns[] =
    {
        2.01055e-05, 0.000316, 0.00155064, 0.00469378, 0.0108486, 0.0210646,
        0.0361723, 0.0566758, 0.0827133, 0.114088, 0.150342, 0.190854,
        0.234913, 0.281784, 0.330724, 0.380993, 0.431862, 0.482618,
        0.532591, 0.581176, 0.627854, 0.672208, 0.713926, 0.752799,
        0.788707, 0.821605, 0.851508, 0.878482, 0.90263, 0.924078,
        0.942979, 0.959502, 0.973827, 0.98614, 0.996618, 1.00542,
        1.01271, 1.01861, 1.02327, 1.02682, 1.02937
    };
    const Foam::scalar tangentialDns[] =
    {
        0.013973, 0.055593, 0.124024, 0.21805, 0.336212, 0.476795,
        0.637512, 0.814902, 1.00369, 1.19662, 1.38509, 1.56047,
        1.71562, 1.84585, 1.94932, 2.0266, 2.07997, 2.11268,
        2.12822, 2.13001, 2.12108, 2.10406, 2.08117, 2.05423,
        2.0247, 1.99376, 1.96231, 1.93101, 1.90034, 1.87065,
        1.84222, 1.81518, 1.78961, 1.7655, 1.74283, 1.7216,
        1.70169, 1.68301, 1.66548, 1.649, 1.63344
    };
    const Foam::scalar eddyViscosityDns[] =
    {
        6.78083e-08, 4.41952e-06, 5.12181e-05, 0.000294273, 0.00114906, 0.00350221,
        0.00894575, 0.0199517, 0.039893, 0.0728846, 0.12356, 0.196873,
        0.298061, 0.432656, 0.606521, 0.825883, 1.09713, 1.42678,
        1.82121, 2.28639, 2.82785, 3.45024, 4.15709, 4.95037,
        5.82973, 6.79264, 7.83397, 8.94547, 10.1164, 11.3352,
        12.5898, 13.8651, 15.1456, 16.4182, 17.6718, 18.8949,
        20.081, 21.2309, 22.3445, 23.4179, 24.4467
    };
    const int nDns = sizeof(yPlusDns)/sizeof(yPlusDns[0]);

    //- The DNS's wall units are used up to here, then blended linearly in
    //  y+ to the RAS model's isotropic values at yPlusIsotropic: the inner
    //  layer's turbulence in wall units is the same at any Reynolds number
    //  up to the log layer (y+ ~ 30), beyond it the outer flow's
    const Foam::scalar yPlusWall = 30;
    const Foam::scalar yPlusIsotropic = 60;

    //- The table's value at y+ (linear in ln y+; y+^p below the first point)
    Foam::scalar dnsValue(const Foam::scalar table[], const Foam::scalar yPlus, const Foam::scalar p)
    {
        if (yPlus <= yPlusDns[0])
        {
            return table[0]*std::pow(Foam::max(yPlus, Foam::scalar(0))/yPlusDns[0], p);
        }
        for (int j = 1; j < nDns; ++j)
        {
            if (yPlus <= yPlusDns[j])
            {
                const Foam::scalar w =
                    std::log(yPlus/yPlusDns[j - 1])/std::log(yPlusDns[j]/yPlusDns[j - 1]);
                return (1 - w)*table[j - 1] + w*table[j];
            }
        }
        return table[nDns - 1];
    }
}


Foam::scalar Foam::eddyFluctuations::anisotropic::dnsWeight(const scalar yPlus)
{
    if (yPlus <= yPlusWall)
    {
        return 1;
    }
    if (yPlus >= yPlusIsotropic)
    {
        return 0;
    }
    return (yPlusIsotropic - yPlus)/(yPlusIsotropic - yPlusWall);
}


void Foam::eddyFluctuations::anisotropic::dnsRms
(
    const scalar yPlus,
    scalar& normal,
    scalar& tangential
)
{
    normal = dnsValue(normalDns, yPlus, 2);
    tangential = dnsValue(tangentialDns, yPlus, 1);
}


Foam::scalar Foam::eddyFluctuations::anisotropic::dnsEddyViscosity
(
    const scalar yPlus
)
{
    return dnsValue(eddyViscosityDns, yPlus, 3);
}


void Foam::eddyFluctuations::anisotropic::rms
(
    const scalar k,
    const scalar yPlus,
    const scalar uTau,
    scalar& normal,
    scalar& tangential
) const
{
    const scalar w = dnsWeight(yPlus);
    const scalar iso = std::sqrt(2*max(k, scalar(0))/3);
    normal = tangential = iso;
    if (w > 0)
    {
        scalar n, t;
        dnsRms(yPlus, n, t);
        normal = w*uTau*n + (1 - w)*iso;
        tangential = w*uTau*t + (1 - w)*iso;
    }
}


Foam::scalar Foam::eddyFluctuations::anisotropic::eddyViscosity
(
    const scalar nut,
    const scalar yPlus,
    const scalar uTau,
    const scalar nu
) const
{
    const scalar w = dnsWeight(yPlus);
    const scalar ras = max(nut, scalar(0));
    return w > 0 ? w*nu*dnsEddyViscosity(yPlus) + (1 - w)*ras : ras;
}
