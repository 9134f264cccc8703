#include "core/subject.h"

#include <cctype>

namespace hamilton {

std::optional<double> SubjectMeasurements::Get(std::string_view name) const {
  const SubjectValue* v = Find(name);
  if (!v) return std::nullopt;
  return v->value;
}

const SubjectValue* SubjectMeasurements::Find(std::string_view name) const {
  const auto it = values.find(name);
  return it == values.end() ? nullptr : &it->second;
}

void SubjectMeasurements::MergeFallback(const SubjectMeasurements& fallback) {
  for (const auto& [name, value] : fallback.values) values.emplace(name, value);
}

std::string ViconNameFromProcessing(std::string_view name) {
  const bool sided = name.size() > 2 && (name[0] == 'L' || name[0] == 'R') &&
                     std::isupper(static_cast<unsigned char>(name[1]));
  if (!sided) return std::string(name);
  return (name[0] == 'L' ? "Left" : "Right") + std::string(name.substr(1));
}

}  // namespace hamilton
