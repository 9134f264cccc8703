// The C3D parameter tree: parameter values, strings with continuations, group and file look-ups,
// analog scaling.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/io/c3d.h"
#include "core/io/c3d_internal.h"

namespace hamilton {

using c3d_internal::EqualsIgnoreCase;

namespace c3d_internal {

bool EqualsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::toupper(static_cast<unsigned char>(a[i])) !=
        std::toupper(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

std::string Trim(std::string_view s) {
  size_t begin = 0, end = s.size();
  while (begin < end && (s[begin] == ' ' || s[begin] == '\0')) ++begin;
  while (end > begin && (s[end - 1] == ' ' || s[end - 1] == '\0')) --end;
  return std::string(s.substr(begin, end - begin));
}

}  // namespace c3d_internal

// ---- C3dParameter ----------------------------------------------------------------------------

size_t C3dParameter::NumElements() const {
  size_t n = 1;
  for (int d : dimensions) n *= static_cast<size_t>(std::max(d, 0));
  return n;
}

double C3dParameter::Number(size_t i) const {
  switch (type) {
    case C3dType::kChar:
    case C3dType::kByte:
      return bytes.at(i);
    case C3dType::kInt16:
      return ints.at(i);
    case C3dType::kFloat:
      return floats.at(i);
  }
  return 0.0;
}

double C3dParameter::UnsignedNumber(size_t i) const {
  if (type == C3dType::kInt16) return static_cast<uint16_t>(ints.at(i));
  return Number(i);
}

std::vector<std::string> C3dParameter::Strings() const {
  std::vector<std::string> out;
  if (type != C3dType::kChar) return out;
  if (dimensions.empty()) {
    if (!bytes.empty())
      out.push_back(
          c3d_internal::Trim({reinterpret_cast<const char*>(bytes.data()), bytes.size()}));
    return out;
  }
  const size_t length = static_cast<size_t>(std::max(dimensions[0], 0));
  size_t count = 1;
  for (size_t d = 1; d < dimensions.size(); ++d)
    count *= static_cast<size_t>(std::max(dimensions[d], 0));
  out.reserve(count);
  for (size_t s = 0; s < count; ++s) {
    const size_t begin = std::min(s * length, bytes.size());
    const size_t end = std::min(begin + length, bytes.size());
    out.push_back(
        c3d_internal::Trim({reinterpret_cast<const char*>(bytes.data()) + begin, end - begin}));
  }
  return out;
}

std::string C3dParameter::String() const {
  const std::vector<std::string> strings = Strings();
  return strings.empty() ? std::string() : strings.front();
}

C3dParameter C3dParameter::Int16s(std::string name, std::vector<int16_t> values,
                                  std::vector<int> dimensions) {
  C3dParameter p;
  p.name = std::move(name);
  p.type = C3dType::kInt16;
  if (dimensions.empty() && values.size() != 1) dimensions = {static_cast<int>(values.size())};
  p.dimensions = std::move(dimensions);
  p.ints = std::move(values);
  CheckArgument(p.ints.size() == p.NumElements(), "C3dParameter " + p.name + ": size mismatch");
  return p;
}

C3dParameter C3dParameter::Floats(std::string name, std::vector<float> values,
                                  std::vector<int> dimensions) {
  C3dParameter p;
  p.name = std::move(name);
  p.type = C3dType::kFloat;
  if (dimensions.empty() && values.size() != 1) dimensions = {static_cast<int>(values.size())};
  p.dimensions = std::move(dimensions);
  p.floats = std::move(values);
  CheckArgument(p.floats.size() == p.NumElements(), "C3dParameter " + p.name + ": size mismatch");
  return p;
}

C3dParameter C3dParameter::Strings(std::string name, const std::vector<std::string>& values,
                                   bool scalar) {
  C3dParameter p;
  p.name = std::move(name);
  p.type = C3dType::kChar;
  size_t length = 1;
  for (const std::string& v : values) length = std::max(length, v.size());
  if (scalar && values.size() == 1) {
    p.dimensions = {static_cast<int>(values[0].size())};
    p.bytes.assign(values[0].begin(), values[0].end());
    return p;
  }
  p.dimensions = {static_cast<int>(length), static_cast<int>(values.size())};
  p.bytes.assign(length * values.size(), ' ');
  for (size_t i = 0; i < values.size(); ++i)
    std::copy(values[i].begin(), values[i].end(), p.bytes.begin() + i * length);
  return p;
}

// ---- C3dGroup / C3dFile lookups -----------------------------------------------------------------

const C3dParameter* C3dGroup::Find(std::string_view parameter) const {
  for (const C3dParameter& p : parameters)
    if (EqualsIgnoreCase(p.name, parameter)) return &p;
  return nullptr;
}

C3dParameter* C3dGroup::Find(std::string_view parameter) {
  return const_cast<C3dParameter*>(std::as_const(*this).Find(parameter));
}

const C3dGroup* C3dFile::FindGroup(std::string_view group) const {
  for (const C3dGroup& g : groups)
    if (EqualsIgnoreCase(g.name, group)) return &g;
  return nullptr;
}

C3dGroup* C3dFile::FindGroup(std::string_view group) {
  return const_cast<C3dGroup*>(std::as_const(*this).FindGroup(group));
}

const C3dParameter* C3dFile::Find(std::string_view group, std::string_view parameter) const {
  const C3dGroup* g = FindGroup(group);
  return g ? g->Find(parameter) : nullptr;
}

C3dParameter& C3dFile::Set(std::string_view group, C3dParameter parameter) {
  C3dGroup* g = FindGroup(group);
  if (!g) {
    int id = 1;
    for (const C3dGroup& other : groups) id = std::max(id, other.id + 1);
    groups.push_back(C3dGroup{std::string(group), id, false, "", {}});
    g = &groups.back();
  }
  if (C3dParameter* old = g->Find(parameter.name)) {
    if (parameter.description.empty()) parameter.description = old->description;
    parameter.locked = old->locked;
    *old = std::move(parameter);
    return *old;
  }
  g->parameters.push_back(std::move(parameter));
  return g->parameters.back();
}

std::vector<std::string> C3dFile::StringsWithContinuations(std::string_view group,
                                                           std::string_view base) const {
  std::vector<std::string> out;
  const C3dGroup* g = FindGroup(group);
  if (!g) return out;
  for (int k = 1; k < 1000; ++k) {
    const std::string name = k == 1 ? std::string(base) : std::string(base) + std::to_string(k);
    const C3dParameter* p = g->Find(name);
    if (!p) break;
    for (std::string& s : p->Strings()) out.push_back(std::move(s));
  }
  return out;
}

std::vector<std::string> C3dFile::PointLabels() const {
  std::vector<std::string> labels = StringsWithContinuations("POINT", "LABELS");
  labels.resize(static_cast<size_t>(std::max(num_points, 0)));
  return labels;
}

std::vector<std::string> C3dFile::AnalogLabels() const {
  std::vector<std::string> labels = StringsWithContinuations("ANALOG", "LABELS");
  labels.resize(static_cast<size_t>(std::max(num_analog_channels, 0)));
  return labels;
}

std::string C3dFile::PointUnits() const {
  const C3dParameter* p = Find("POINT", "UNITS");
  const std::string units = p ? p->String() : std::string();
  return units.empty() ? "mm" : units;
}

double C3dFile::PointRateHz() const {
  const C3dParameter* p = Find("POINT", "RATE");
  if (p && p->NumElements() >= 1 && p->type != C3dType::kChar) {
    const double rate = p->Number(0);
    if (std::isfinite(rate) && rate > 0.0) return rate;
  }
  return frame_rate_hz;
}

namespace {

// Element i of GROUP:NAME (continued in NAME2, NAME3 … past 255 elements), or `fallback` when
// absent, too short or of char type.
double NumberOr(const C3dFile& file, std::string_view group, std::string_view name, size_t i,
                double fallback) {
  const C3dGroup* g = file.FindGroup(group);
  if (!g) return fallback;
  for (int k = 1; k < 1000; ++k) {
    const C3dParameter* p =
        g->Find(k == 1 ? std::string(name) : std::string(name) + std::to_string(k));
    if (!p || p->type == C3dType::kChar) return fallback;
    const size_t n = p->NumElements();
    if (i < n) return p->Number(i);
    if (n == 0) return fallback;
    i -= n;
  }
  return fallback;
}

}  // namespace

double C3dFile::AnalogValue(int frame, int sample, int channel) const {
  const size_t index =
      (static_cast<size_t>(frame) * analog_samples_per_frame + sample) * num_analog_channels +
      channel;
  const double offset = NumberOr(*this, "ANALOG", "OFFSET", channel, 0.0);
  const double scale = NumberOr(*this, "ANALOG", "SCALE", channel, 1.0);
  const double gen_scale = NumberOr(*this, "ANALOG", "GEN_SCALE", 0, 1.0);
  return (analog.at(index) - offset) * scale * gen_scale;
}

std::vector<double> C3dFile::AnalogChannelValues(int channel) const {
  CheckArgument(channel >= 0 && channel < num_analog_channels,
                "C3D: no analog channel " + std::to_string(channel));
  const double offset = NumberOr(*this, "ANALOG", "OFFSET", channel, 0.0);
  const double factor = NumberOr(*this, "ANALOG", "SCALE", channel, 1.0) *
                        NumberOr(*this, "ANALOG", "GEN_SCALE", 0, 1.0);
  const size_t count = static_cast<size_t>(num_frames) * analog_samples_per_frame;
  std::vector<double> values(count);
  for (size_t i = 0; i < count; ++i)
    values[i] = (analog.at(i * num_analog_channels + channel) - offset) * factor;
  return values;
}

}  // namespace hamilton
