// C3D header (block 1) and parameter section: parsing and writing.

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/io/c3d.h"
#include "core/io/c3d_internal.h"

namespace hamilton {

using c3d_internal::ByteReader;
using c3d_internal::ByteWriter;
using c3d_internal::EqualsIgnoreCase;
using c3d_internal::kBlockSize;

// ---- Parsing ------------------------------------------------------------------------------------

namespace c3d_internal {
namespace {

constexpr int kEventKey = 12345;
constexpr size_t kMaxEvents = 18;

void ParseHeaderEvents(const ByteReader& r, C3dFile& file) {
  // Word 151: number of events; words 153..188 times, 189..197 display flags, 199..234 labels.
  const int count = r.I16(300, "the header");
  if (count <= 0) return;
  const size_t n = std::min<size_t>(static_cast<size_t>(count), kMaxEvents);
  if (static_cast<size_t>(count) > kMaxEvents)
    file.warnings.push_back("header declares " + std::to_string(count) +
                            " events; the header holds at most 18, kept 18");
  for (size_t i = 0; i < n; ++i) {
    C3dEvent event;
    event.time_s = r.F32(304 + 4 * i, "the header");
    event.displayed = r.U8(376 + i, "the header") != 0;
    const uint8_t* label = r.data() + 396 + 4 * i;
    event.label = Trim({reinterpret_cast<const char*>(label), 4});
    file.events.push_back(std::move(event));
  }
}

// Reads the entry's data into the parameter; `position` is just after its dimensions.
void ParseParameterData(const ByteReader& r, size_t position, size_t count, C3dParameter& p) {
  const size_t element = static_cast<size_t>(std::abs(static_cast<int>(p.type)));
  // count * element cannot overflow: count is a product of at most 7 bytes checked against size.
  r.Need(position, count * element, ("the data of parameter " + p.name).c_str());
  const uint8_t* data = r.data() + position;
  switch (p.type) {
    case C3dType::kChar:
    case C3dType::kByte:
      p.bytes.assign(data, data + count);
      break;
    case C3dType::kInt16:
      p.ints.resize(count);
      for (size_t i = 0; i < count; ++i) p.ints[i] = DecodeInt16(data + 2 * i, r.processor());
      break;
    case C3dType::kFloat:
      p.floats.resize(count);
      for (size_t i = 0; i < count; ++i) p.floats[i] = DecodeFloat(data + 4 * i, r.processor());
      break;
  }
}

// Reads a description of `length` bytes at `position` but never past `end` (the next entry): the
// tolerant read of entries whose description length byte is missing (OptiTrack's POINT:LABELS).
// `natural_end` is where the entry ends by its own content.
std::string ReadDescription(const ByteReader& r, size_t position, size_t end, size_t& natural_end) {
  natural_end = position;
  if (position >= end || position >= r.size()) return {};
  const size_t length = r.data()[position];
  const size_t begin = position + 1;
  natural_end = begin + length;
  const size_t stop = std::min({begin + length, end, r.size()});
  if (stop <= begin) return {};
  return std::string(reinterpret_cast<const char*>(r.data()) + begin, stop - begin);
}

struct RawEntry {
  bool group = false;
  int group_id = 0;
  C3dParameter parameter;  // for a group: name, locked, description
};

// Where the next entry starts when the offset and the entry's content disagree: the content's end
// when the offset is byte-swapped (the SGI sample02 files) or points past the file.
size_t ChooseNext(const ByteReader& r, size_t offset_position, size_t offset, size_t next,
                  size_t natural_end, RawEntry& entry, std::vector<std::string>& warnings) {
  if (next == 0 || next == natural_end || natural_end > r.size()) return next;
  const size_t swapped = ((offset & 0xFF) << 8) | (offset >> 8);
  if (offset_position + swapped == natural_end || next > r.size()) {
    warnings.push_back("byte " + std::to_string(offset_position) + ": the offset after " +
                       entry.parameter.name + " (" + std::to_string(offset) +
                       ") does not match its content; continued where the content ends");
    return natural_end;
  }
  return next;
}

// Parses the entry at `position`; returns the position of the next one, 0 for the last.
size_t ParseEntry(const ByteReader& r, size_t position, RawEntry& entry,
                  std::vector<std::string>& warnings) {
  const auto name_length_signed = static_cast<int8_t>(r.U8(position, "a parameter entry"));
  const auto id = static_cast<int8_t>(r.U8(position + 1, "a parameter entry"));
  const size_t name_length = static_cast<size_t>(std::abs(int{name_length_signed}));
  r.Need(position + 2, name_length + 2, "a parameter name");
  entry.parameter.name.assign(reinterpret_cast<const char*>(r.data()) + position + 2, name_length);
  entry.parameter.locked = name_length_signed < 0;
  entry.group = id < 0;
  entry.group_id = std::abs(int{id});
  const size_t offset_position = position + 2 + name_length;
  const size_t offset = r.U16(offset_position, "a parameter entry");
  if (offset != 0 && offset < 2)
    r.Fail(offset_position, "parameter " + entry.parameter.name + ": offset to the next entry is " +
                                std::to_string(offset) + " (at least 2 expected)");
  const size_t next = offset == 0 ? 0 : offset_position + offset;
  const size_t body = offset_position + 2;
  const size_t end = next == 0 ? r.size() : next;
  size_t natural_end = 0;
  if (entry.group) {
    entry.parameter.description = ReadDescription(r, body, end, natural_end);
    return ChooseNext(r, offset_position, offset, next, natural_end, entry, warnings);
  }
  C3dParameter& p = entry.parameter;
  const auto type = static_cast<int8_t>(r.U8(body, "a parameter entry"));
  if (type != -1 && type != 1 && type != 2 && type != 4)
    r.Fail(body, "parameter " + p.name + ": type " + std::to_string(type) +
                     " (expected -1 char, 1 byte, 2 int16 or 4 float)");
  p.type = static_cast<C3dType>(type);
  const size_t num_dimensions = r.U8(body + 1, "a parameter entry");
  if (num_dimensions > 7)
    r.Fail(body + 1, "parameter " + p.name + ": " + std::to_string(num_dimensions) +
                         " dimensions (at most 7)");
  r.Need(body + 2, num_dimensions, "the dimensions of a parameter");
  size_t count = 1;
  for (size_t d = 0; d < num_dimensions; ++d) {
    const int dimension = r.data()[body + 2 + d];
    p.dimensions.push_back(dimension);
    count *= static_cast<size_t>(dimension);
    if (count > r.size())
      r.Fail(body + 2 + d, "parameter " + p.name + ": dimensions exceed the file");
  }
  const size_t data_position = body + 2 + num_dimensions;
  ParseParameterData(r, data_position, count, p);
  const size_t element = static_cast<size_t>(std::abs(type));
  p.description = ReadDescription(r, data_position + count * element, end, natural_end);
  return ChooseNext(r, offset_position, offset, next, natural_end, entry, warnings);
}

void AttachEntries(std::vector<RawEntry>& entries, C3dFile& file) {
  for (RawEntry& e : entries) {
    if (!e.group) continue;
    bool duplicate = false;
    for (const C3dGroup& g : file.groups) duplicate = duplicate || g.id == e.group_id;
    if (duplicate) {
      file.warnings.push_back("group " + e.parameter.name + " repeats group id " +
                              std::to_string(e.group_id) + "; its entry was dropped");
      continue;
    }
    file.groups.push_back(
        C3dGroup{e.parameter.name, e.group_id, e.parameter.locked, e.parameter.description, {}});
  }
  for (RawEntry& e : entries) {
    if (e.group) continue;
    C3dGroup* group = nullptr;
    for (C3dGroup& g : file.groups)
      if (g.id == e.group_id) group = &g;
    if (!group) {
      file.warnings.push_back("parameter " + e.parameter.name + " belongs to no group (id " +
                              std::to_string(e.group_id) + "); kept in group UNNAMED" +
                              std::to_string(e.group_id));
      file.groups.push_back(
          C3dGroup{"UNNAMED" + std::to_string(e.group_id), e.group_id, false, "", {}});
      group = &file.groups.back();
    }
    group->parameters.push_back(std::move(e.parameter));
  }
}

void ParseParameterSection(const ByteReader& r, size_t start, C3dFile& file) {
  // The entries chain through their offsets; the declared block count is often wrong (PhoeniX
  // files declare 3 blocks and use 6), so only the file's end bounds the section.
  const size_t declared_end = start + r.U8(start + 2, "the parameter section header") * kBlockSize;
  std::vector<RawEntry> entries;
  size_t position = start + 4;
  bool past_declared_end = false;
  while (position + 2 <= r.size()) {
    past_declared_end = past_declared_end || position >= declared_end;
    const auto name_length = static_cast<int8_t>(r.data()[position]);
    if (name_length == 0 || r.data()[position + 1] == 0) break;  // end of the section
    RawEntry entry;
    const size_t next = ParseEntry(r, position, entry, file.warnings);
    entries.push_back(std::move(entry));
    if (next == 0) break;
    position = next;  // next > position: offsets are >= 2 past the name
  }
  if (past_declared_end)
    file.warnings.push_back("the parameters run past the " +
                            std::to_string((declared_end - start) / kBlockSize) +
                            " blocks the parameter section declares");
  AttachEntries(entries, file);
}

}  // namespace

C3dLayout ParseHeaderAndParameters(const ByteReader& header_reader, C3dFile& file) {
  const ByteReader& r0 = header_reader;
  if (r0.size() < kBlockSize)
    r0.Fail(0, "not a C3D file: " + std::to_string(r0.size()) +
                   " bytes, shorter than the 512-byte header");
  const uint8_t parameter_block = r0.data()[0];
  if (r0.data()[1] != 0x50)
    r0.Fail(1, "not a C3D file: byte 1 is " + std::to_string(r0.data()[1]) + " (0x50 expected)");
  if (parameter_block < 2)
    r0.Fail(0, "the parameter section is said to start at block " +
                   std::to_string(parameter_block) + " (2 or more expected)");
  C3dLayout layout;
  layout.parameter_offset = (parameter_block - 1) * kBlockSize;
  const uint8_t processor = r0.U8(layout.parameter_offset + 3, "the parameter section header");
  if (processor < 84 || processor > 86)
    r0.Fail(layout.parameter_offset + 3, "processor type " + std::to_string(processor) +
                                             " (expected 84 Intel, 85 DEC or 86 SGI/MIPS)");
  file.processor = static_cast<C3dProcessor>(processor);
  const ByteReader r(std::span<const uint8_t>(r0.data(), r0.size()), r0.name(), file.processor);

  layout.header_points = r.U16(2, "the header");
  layout.header_analog_total = r.U16(4, "the header");
  layout.header_first_frame = r.U16(6, "the header");
  layout.header_last_frame = r.U16(8, "the header");
  file.max_interpolation_gap = r.U16(10, "the header");
  file.scale = r.F32(12, "the header");
  layout.header_data_start = r.U16(16, "the header");
  layout.header_analog_per_frame = r.U16(18, "the header");
  file.frame_rate_hz = r.F32(20, "the header");
  if (r.I16(298, "the header") == kEventKey || r.I16(300, "the header") > 0)
    ParseHeaderEvents(r, file);
  ParseParameterSection(r, layout.parameter_offset, file);
  return layout;
}

// ---- Writing ------------------------------------------------------------------------------------

namespace {

void CheckWritable(const C3dGroup& g, const C3dParameter* p) {
  const std::string& name = p ? p->name : g.name;
  const std::string what = p ? g.name + ":" + p->name : "group " + g.name;
  CheckArgument(!name.empty() && name.size() <= 127,
                "C3D " + what + ": name must have 1..127 characters");
  const std::string& description = p ? p->description : g.description;
  CheckArgument(description.size() <= 255, "C3D " + what + ": description longer than 255");
  CheckArgument(g.id >= 1 && g.id <= 127, "C3D group " + g.name + ": id must be 1..127");
  if (!p) return;
  CheckArgument(p->dimensions.size() <= 7, "C3D " + what + ": more than 7 dimensions");
  for (int d : p->dimensions)
    CheckArgument(d >= 0 && d <= 255, "C3D " + what +
                                          ": a dimension outside 0..255 "
                                          "(split long lists into NAME2, NAME3 …)");
  const size_t n = p->NumElements();
  const size_t stored = p->type == C3dType::kInt16   ? p->ints.size()
                        : p->type == C3dType::kFloat ? p->floats.size()
                                                     : p->bytes.size();
  CheckArgument(stored == n, "C3D " + what + ": " + std::to_string(stored) +
                                 " elements stored for dimensions of " + std::to_string(n));
}

size_t EntrySize(const C3dGroup& g, const C3dParameter* p) {
  if (!p) return 2 + g.name.size() + 2 + 1 + g.description.size();
  const size_t element = static_cast<size_t>(std::abs(static_cast<int>(p->type)));
  return 2 + p->name.size() + 2 + 2 + p->dimensions.size() + p->NumElements() * element + 1 +
         p->description.size();
}

void WriteEntryStart(ByteWriter& out, const std::string& name, bool locked, int id, size_t size,
                     bool last) {
  const int length = static_cast<int>(name.size());
  out.U8(static_cast<uint8_t>(static_cast<int8_t>(locked ? -length : length)));
  out.U8(static_cast<uint8_t>(static_cast<int8_t>(id)));
  out.Bytes(name.data(), name.size());
  const size_t offset = size - 2 - name.size();
  CheckArgument(offset <= 0xFFFF, "C3D parameter " + name + " is longer than 65535 bytes");
  out.I16(last ? int16_t{0} : static_cast<int16_t>(static_cast<uint16_t>(offset)));
}

void WriteParameterEntry(ByteWriter& out, const C3dGroup& g, const C3dParameter& p, bool last) {
  WriteEntryStart(out, p.name, p.locked, g.id, EntrySize(g, &p), last);
  out.U8(static_cast<uint8_t>(static_cast<int8_t>(p.type)));
  out.U8(static_cast<uint8_t>(p.dimensions.size()));
  for (int d : p.dimensions) out.U8(static_cast<uint8_t>(d));
  switch (p.type) {
    case C3dType::kChar:
    case C3dType::kByte:
      out.Bytes(p.bytes.data(), p.bytes.size());
      break;
    case C3dType::kInt16:
      for (int16_t v : p.ints) out.I16(v);
      break;
    case C3dType::kFloat:
      for (float v : p.floats) out.F32(v);
      break;
  }
  out.U8(static_cast<uint8_t>(p.description.size()));
  out.Bytes(p.description.data(), p.description.size());
}

bool IsPointDataStart(const C3dGroup& g, const C3dParameter& p) {
  return EqualsIgnoreCase(g.name, "POINT") && EqualsIgnoreCase(p.name, "DATA_START");
}

using PreparedParameters = std::vector<std::pair<const C3dGroup*, C3dParameter>>;

// The parameters as written: POINT:DATA_START set to the data section, other groups' DATA_START
// moved with the trailing data.
PreparedParameters PrepareParameters(const C3dFile& file, int data_start_block,
                                     int trailing_shift) {
  PreparedParameters parameters;
  for (const C3dGroup& g : file.groups) {
    CheckWritable(g, nullptr);
    for (const C3dParameter& p : g.parameters) {
      CheckWritable(g, &p);
      C3dParameter copy = p;
      const bool data_start =
          EqualsIgnoreCase(p.name, "DATA_START") && p.type == C3dType::kInt16 && p.ints.size() == 1;
      if (IsPointDataStart(g, p)) {
        copy = C3dParameter::Int16s(p.name, {static_cast<int16_t>(data_start_block)});
        copy.description = p.description;
        copy.locked = p.locked;
      } else if (data_start && trailing_shift != 0 && file.trailing_block > 0 &&
                 static_cast<uint16_t>(p.ints[0]) >= file.trailing_block) {
        copy.ints[0] = static_cast<int16_t>(static_cast<uint16_t>(p.ints[0]) + trailing_shift);
      }
      parameters.emplace_back(&g, std::move(copy));
    }
  }
  return parameters;
}

size_t SectionSize(const C3dFile& file, const PreparedParameters& parameters) {
  size_t size = 4 + 2;  // the section header and the terminating empty entry
  for (const C3dGroup& g : file.groups) size += EntrySize(g, nullptr);
  for (const auto& [g, p] : parameters) size += EntrySize(*g, &p);
  return (size + kBlockSize - 1) / kBlockSize * kBlockSize;
}

}  // namespace

size_t ParameterSectionSize(const C3dFile& file) {
  return SectionSize(file, PrepareParameters(file, 0, 0));
}

void WriteParameters(const C3dFile& file, int data_start_block, int trailing_shift,
                     ByteWriter& out) {
  const PreparedParameters parameters = PrepareParameters(file, data_start_block, trailing_shift);
  const size_t size = SectionSize(file, parameters);
  const size_t blocks = size / kBlockSize;
  CheckArgument(blocks <= 255, "C3D parameter section longer than 255 blocks");
  const size_t start = out.Grow(0);
  out.U8(1);
  out.U8(0x50);
  out.U8(static_cast<uint8_t>(blocks));
  out.U8(static_cast<uint8_t>(file.processor));
  for (const C3dGroup& g : file.groups) {
    WriteEntryStart(out, g.name, g.locked, -g.id, EntrySize(g, nullptr), false);
    out.U8(static_cast<uint8_t>(g.description.size()));
    out.Bytes(g.description.data(), g.description.size());
  }
  for (size_t i = 0; i < parameters.size(); ++i)
    WriteParameterEntry(out, *parameters[i].first, parameters[i].second,
                        i + 1 == parameters.size());
  out.U8(0);
  out.U8(0);
  out.PadToBlock();
  CheckArgument(out.Grow(0) - start == size, "C3D parameter section size mismatch");
}

void WriteHeader(const C3dFile& file, int parameter_block, int data_start_block, ByteWriter& out) {
  const size_t start = out.Grow(0);
  const auto u16 = [&](long long v) {
    out.I16(static_cast<int16_t>(static_cast<uint16_t>(std::clamp<long long>(v, 0, 0xFFFF))));
  };
  out.U8(static_cast<uint8_t>(parameter_block));
  out.U8(0x50);
  u16(file.num_points);
  u16(static_cast<long long>(file.num_analog_channels) * file.analog_samples_per_frame);
  const long long first = file.first_frame;
  u16(first);
  u16(first + file.num_frames - 1);
  u16(file.max_interpolation_gap);
  out.F32(file.scale);
  u16(data_start_block);
  u16(file.analog_samples_per_frame);
  out.F32(file.frame_rate_hz);
  out.Grow(298 - 24);  // words 13..149 (no label and range section)
  const size_t events = std::min<size_t>(file.events.size(), kMaxEvents);
  out.I16(static_cast<int16_t>(kEventKey));  // word 150: 4-character event labels
  out.I16(static_cast<int16_t>(events));
  out.I16(0);
  for (size_t i = 0; i < kMaxEvents; ++i) out.F32(i < events ? file.events[i].time_s : 0.0f);
  for (size_t i = 0; i < kMaxEvents; ++i) out.U8(i < events && file.events[i].displayed ? 1 : 0);
  out.I16(0);
  for (size_t i = 0; i < kMaxEvents; ++i) {
    char label[4] = {' ', ' ', ' ', ' '};
    if (i < events)
      std::copy_n(file.events[i].label.begin(), std::min<size_t>(4, file.events[i].label.size()),
                  label);
    out.Bytes(label, 4);
  }
  out.Grow(kBlockSize - (out.Grow(0) - start));
}

}  // namespace c3d_internal
}  // namespace hamilton
