#include "core/io/subject_io.h"

#include <cstdlib>
#include <regex>

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "core/io/csv.h"
#include "core/io/toml_util.h"

namespace hamilton {

namespace {

bool HasExtension(const std::filesystem::path& path, const char* ext) {
  std::string e = path.extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e == ext;
}

int LineAt(const std::string& text, size_t offset) {
  int line = 1;
  for (size_t i = 0; i < offset && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

// The value of attribute `name` inside one element's text, or "" when absent.
std::string Attribute(const std::string& element, const std::string& name, bool* found) {
  const std::regex re("\\b" + name + "\\s*=\\s*\"([^\"]*)\"");
  std::smatch m;
  *found = std::regex_search(element, m, re);
  return *found ? m[1].str() : "";
}

}  // namespace

SubjectMeasurements ReadSubjectToml(const std::filesystem::path& path) {
  const std::string file = path.string();
  const toml::table doc = toml_util::ParseFile(path);
  const toml::table* subject = doc["subject"].as_table();
  CheckInput(subject != nullptr, file, "[subject]", "missing table");
  SubjectMeasurements out;
  for (const auto& [key, node] : *subject) {
    const std::string name(key.str());
    if (const auto* b = node.as_boolean()) {
      out.Set(name, b->get() ? 1.0 : 0.0, file);
    } else if (const std::optional<double> v = node.value<double>()) {
      out.Set(name, *v, file);
    } else {
      throw InputError(
          file, "[subject]." + name + " (line " + std::to_string(toml_util::LineOf(node)) + ")",
          "want a number or a boolean");
    }
  }
  return out;
}

SubjectMeasurements ReadVsk(const std::filesystem::path& path) {
  const std::string file = path.string();
  const std::string text = ReadFileToString(path);
  SubjectMeasurements out;
  const std::regex element("<Parameter\\b[^>]*>");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), element);
       it != std::sregex_iterator(); ++it) {
    const std::string e = it->str();
    bool has_name = false, has_value = false;
    const std::string name = Attribute(e, "NAME", &has_name);
    const std::string value = Attribute(e, "VALUE", &has_value);
    if (!has_name || !has_value) continue;  // a parameter without a value: the model's default
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    CheckInput(end != value.c_str() && *end == '\0', file,
               "line " + std::to_string(LineAt(text, it->position())),
               "Parameter " + name + ": VALUE \"" + value + "\" is not a number");
    out.Set(name, v, file);
  }
  return out;
}

void WriteSubjectToml(const std::filesystem::path& path, const SubjectMeasurements& measurements,
                      const std::string& comment) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    if (!comment.empty()) out << "# " << comment << "\n";
    out << "[subject]\n";
    for (const auto& [name, value] : measurements.values) {
      std::string number = csv::FormatDouble(value.value);
      if (number.find_first_of(".en") == std::string::npos) number += ".0";  // a TOML float
      out << name << " = " << number << "\n";
    }
  });
}

SubjectMeasurements ReadSubjectFile(const std::filesystem::path& path) {
  return HasExtension(path, ".vsk") ? ReadVsk(path) : ReadSubjectToml(path);
}

SubjectMeasurements SubjectFromC3dProcessing(const C3dFile& file, const std::string& source) {
  SubjectMeasurements out;
  const C3dGroup* group = file.FindGroup("PROCESSING");
  if (!group) return out;
  for (const C3dParameter& p : group->parameters) {
    if (p.type == C3dType::kChar || p.NumElements() < 1) continue;
    const std::string name = ViconNameFromProcessing(p.name);
    if (out.Find(name)) continue;
    out.Set(name, p.Number(0), "PROCESSING of " + source);
  }
  return out;
}

}  // namespace hamilton
