#include "recorderSettingsIO.H"

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace demCore
{

namespace
{

double toNumber(const std::string& where, const std::string& word)
{
    std::size_t used = 0;
    double value = 0;
    try
    {
        value = std::stod(word, &used);
    }
    catch (const std::exception&)
    {
        used = 0;
    }
    if (used != word.size() || !std::isfinite(value))
    {
        throw std::runtime_error(where + " = '" + word + "' is not a finite number");
    }
    return value;
}

bool toBool(const std::string& where, const std::string& word)
{
    if (word == "1" || word == "yes" || word == "true" || word == "on") return true;
    if (word == "0" || word == "no" || word == "false" || word == "off") return false;
    throw std::runtime_error(where + " = '" + word + "' is not a switch; allowed: yes, no, 1, 0, true, false");
}

} // End anonymous namespace


RecorderSettings readRecorderSettings(const std::string& path)
{
    std::ifstream in(path);
    if (!in.good())
    {
        throw std::runtime_error("recorder settings " + path + " not found");
    }
    RecorderSettings s;
    using Setter = std::function<void(const std::string&, const std::vector<std::string>&)>;
    auto one = [](const std::string& where, const std::vector<std::string>& w) -> const std::string&
    {
        if (w.size() != 1)
        {
            throw std::runtime_error(where + ": expected one value, got " + std::to_string(w.size()));
        }
        return w[0];
    };
    const std::map<std::string, Setter> setters =
    {
        {"outputDir", [&](auto& k, auto& w) { s.outputDir = one(k, w); }},
        {"wallFixId", [&](auto& k, auto& w) { s.wallFixId = one(k, w); }},
        {"wallNames", [&](auto&, auto& w) { s.wallNames = w; }},
        {"layerOfType", [&](auto& k, auto& w)
            {
                for (const auto& l : w)
                {
                    if (l != "I" && l != "J" && l != "F" && l != "wall")
                    {
                        throw std::runtime_error
                        (
                            k + ": layer '" + l + "' is not known; allowed: I, J, F, wall"
                            " (a type no particle has)"
                        );
                    }
                }
                s.layerOfType = w;
            }},
        {"targetZ", [&](auto& k, auto& w) { s.targetZ = toNumber(k, one(k, w)); }},
        {"targetRInner", [&](auto& k, auto& w) { s.targetRInner = toNumber(k, one(k, w)); }},
        {"targetROuter", [&](auto& k, auto& w) { s.targetROuter = toNumber(k, one(k, w)); }},
        {"impacts", [&](auto& k, auto& w) { s.impacts = toBool(k, one(k, w)); }},
        {"collisions", [&](auto& k, auto& w) { s.collisions = toBool(k, one(k, w)); }},
        {"collisionDistance", [&](auto& k, auto& w) { s.collisionDistance = toNumber(k, one(k, w)); }},
        {"snapshotDistance", [&](auto& k, auto& w)
            {
                s.snapshotDistance = toNumber(k, one(k, w));
                if (s.snapshotDistance < 0) throw std::runtime_error(k + " = " + w[0] + " is out of range; allowed: >= 0");
            }},
        {"snapshotEvery", [&](auto& k, auto& w)
            {
                const double v = toNumber(k, one(k, w));
                if (v < 0 || v != std::floor(v))
                {
                    throw std::runtime_error(k + " = " + w[0] + " is out of range; allowed: integer >= 0");
                }
                s.snapshotEvery = long(v);
            }},
    };

    std::string line;
    int lineNo = 0;
    while (std::getline(in, line))
    {
        ++lineNo;
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        std::istringstream words(line);
        std::string key;
        if (!(words >> key)) continue;
        std::vector<std::string> values;
        for (std::string w; words >> w;) values.push_back(w);
        const std::string where = path + ":" + std::to_string(lineNo) + ": " + key;
        const auto setter = setters.find(key);
        if (setter == setters.end())
        {
            std::string allowed;
            for (const auto& kv : setters) allowed += (allowed.empty() ? "" : ", ") + kv.first;
            throw std::runtime_error(where + " is not a recorder setting; allowed: " + allowed);
        }
        if (values.empty())
        {
            throw std::runtime_error(where + " has no value");
        }
        setter->second(where, values);
    }
    if (s.targetROuter < s.targetRInner)
    {
        throw std::runtime_error(path + ": targetROuter must not be smaller than targetRInner");
    }
    return s;
}

} // End namespace demCore
