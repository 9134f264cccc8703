#pragma once
// Subject measurements from the files labs have (DESIGN.md "subject.toml"): Hamilton's
// subject.toml, a Vicon .vsk subject file, or the PROCESSING group of a static C3D, all under
// Vicon's subject-parameter names in millimetres, kilograms and radians (docs/models.md).

#include <filesystem>
#include <string>

#include "core/io/c3d.h"
#include "core/subject.h"

namespace hamilton {

// `[subject]` of a subject.toml: numbers, and booleans (FlatFoot = true) as 1 or 0. Unknown keys
// are kept (a model may use them); a value that is neither is an InputError naming the key and
// line.
SubjectMeasurements ReadSubjectToml(const std::filesystem::path& path);

// The <Parameter NAME="..." VALUE="..."/> elements of a Vicon .vsk file (XML). A Parameter whose
// VALUE is not a number is an InputError naming the file and the line.
SubjectMeasurements ReadVsk(const std::filesystem::path& path);

// Writes `[subject]` with every value (name = number, in its file unit), atomically
// (core/io/atomic_file.h); a first comment line `# <comment>` when comment is not empty.
void WriteSubjectToml(const std::filesystem::path& path, const SubjectMeasurements& measurements,
                      const std::string& comment = "");

// Reads subject.toml, or a .vsk by extension.
SubjectMeasurements ReadSubjectFile(const std::filesystem::path& path);

// The PROCESSING group of a C3D (Vicon writes the subject's parameters there: LLegLength, ...),
// under Vicon's subject-parameter names (LeftLegLength, ...). Empty when the file has no such
// group. When a name occurs twice, the first counts. `source` names the file in the values.
SubjectMeasurements SubjectFromC3dProcessing(const C3dFile& file, const std::string& source);

}  // namespace hamilton
