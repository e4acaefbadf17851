#include "keyValueFile.H"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace demCore
{

void readKeyValueFile
(
    const std::string& path,
    const std::string& what,
    const std::map<std::string, KeyValueSetter>& setters
)
{
    std::ifstream in(path);
    if (!in.good())
    {
        throw std::runtime_error(what + "s " + path + " not found");
    }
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
            throw std::runtime_error(where + " is not a " + what + "; allowed: " + allowed);
        }
        if (values.empty())
        {
            throw std::runtime_error(where + " has no value");
        }
        setter->second(where, values);
    }
}


const std::string& singleValue(const std::string& where, const std::vector<std::string>& values)
{
    if (values.size() != 1)
    {
        throw std::runtime_error(where + ": expected one value, got " + std::to_string(values.size()));
    }
    return values[0];
}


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

} // End namespace demCore
