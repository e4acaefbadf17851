/*---------------------------------------------------------------------------*\
    demCore: the DEM side of the CFD-DEM erosion toolkit (plain C++17, MPI, LIGGGHTS)

Description
    The settings files of demCore (recorders.txt, wetContacts.txt): one
    "key value..." entry a line, '#' starts a comment. readKeyValueFile calls
    the setter of each key with "file:line: key" and the values; unknown keys
    and keys without a value throw std::runtime_error with one line naming
    the file, the key and the allowed keys. The helpers convert one value and
    throw the same way.

SourceFiles
    keyValueFile.C

\*---------------------------------------------------------------------------*/

#ifndef demCore_keyValueFile_H
#define demCore_keyValueFile_H

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace demCore
{

using KeyValueSetter = std::function<void(const std::string& where, const std::vector<std::string>& values)>;

//- Read path ("what" names one entry in messages, e.g. "recorder setting")
void readKeyValueFile
(
    const std::string& path,
    const std::string& what,
    const std::map<std::string, KeyValueSetter>& setters
);

//- The single value of an entry
const std::string& singleValue(const std::string& where, const std::vector<std::string>& values);

//- A finite number
double toNumber(const std::string& where, const std::string& word);

//- A switch: yes/no, 1/0, true/false, on/off
bool toBool(const std::string& where, const std::string& word);

} // End namespace demCore

#endif
