#include "wetContactSettings.H"

#include <map>
#include <stdexcept>

#include "keyValueFile.H"

namespace demCore
{

WetContactSettings readWetContactSettings(const std::string& path)
{
    WetContactSettings s;
    auto positive = [](const std::string& where, const std::vector<std::string>& w, bool zeroAllowed)
    {
        const double v = toNumber(where, singleValue(where, w));
        if (v < 0 || (!zeroAllowed && v == 0))
        {
            throw std::runtime_error
            (
                where + " = " + w[0] + " is out of range; allowed: " + (zeroAllowed ? ">= 0" : "> 0")
            );
        }
        return v;
    };
    const std::map<std::string, KeyValueSetter> setters =
    {
        {"model", [&](auto& k, auto& w) { s.model = singleValue(k, w); }},
        {"viscosity", [&](auto& k, auto& w) { s.viscosity = positive(k, w, false); }},
        {"powerLawK", [&](auto& k, auto& w) { s.powerLawK = positive(k, w, true); }},
        {"powerLawN", [&](auto& k, auto& w) { s.powerLawN = positive(k, w, false); }},
        {"viscosityMin", [&](auto& k, auto& w) { s.viscosityMin = positive(k, w, true); }},
        {"viscosityMax", [&](auto& k, auto& w) { s.viscosityMax = positive(k, w, false); }},
        {"roughness", [&](auto& k, auto& w) { s.roughness = positive(k, w, true); }},
        {"outerCutoff", [&](auto& k, auto& w) { s.outerCutoff = positive(k, w, false); }},
        {"pairs", [&](auto& k, auto& w) { s.pairs = toBool(k, singleValue(k, w)); }},
        {"wallFiles", [&](auto&, auto& w) { s.wallFiles = w; }},
    };
    readKeyValueFile(path, "wet-contact setting", setters);
    if (s.viscosityMax <= s.viscosityMin)
    {
        throw std::runtime_error(path + ": viscosityMax must exceed viscosityMin");
    }
    if (s.model != "none" && s.viscosity <= 0)
    {
        throw std::runtime_error(path + ": viscosity (Pa s, > 0) is required for model " + s.model);
    }
    return s;
}

} // End namespace demCore
