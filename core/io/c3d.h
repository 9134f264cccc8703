#pragma once
// C3D motion-capture files (https://www.c3d.org): reading and writing, with everything a file holds
// kept so that read -> write -> read is the identity, and conversion to and from
// MarkerTrajectories (metres). See docs/c3d.md for what is supported and which fallbacks tolerant
// reads take.
//
// Units: a C3dFile holds the file's numbers in the file's units (POINT:UNITS, usually "mm"); only
// the conversions to MarkerTrajectories change units (to metres).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/trajectories.h"

namespace hamilton {

// The processor type byte of the parameter section: byte order and float format of the whole file.
enum class C3dProcessor : uint8_t {
  kIntel = 84,  // little-endian integers, IEEE floats
  kDec = 85,    // little-endian integers, DEC F floats (16-bit words swapped, exponent bias + 2)
  kMips = 86,   // SGI/MIPS: big-endian integers and IEEE floats
};

// A parameter's element type; the value is the C3D type byte (|value| bytes per element).
enum class C3dType : int8_t { kChar = -1, kByte = 1, kInt16 = 2, kFloat = 4 };

struct C3dParameter {
  std::string name;
  bool locked = false;  // a negative name length in the file
  C3dType type = C3dType::kChar;
  // C3D order: the first dimension varies fastest. Empty for a scalar. For kChar the first
  // dimension is the string length and the others count strings.
  std::vector<int> dimensions;
  std::vector<uint8_t> bytes;  // kChar and kByte elements
  std::vector<int16_t> ints;   // kInt16 elements
  std::vector<float> floats;   // kFloat elements
  std::string description;

  // Product of the dimensions (1 for a scalar).
  size_t NumElements() const;
  // Element i as a number: kByte unsigned, kInt16 signed, kFloat as is, kChar the byte. Throws
  // std::out_of_range when there is no element i.
  double Number(size_t i = 0) const;
  // Element i of a kInt16 parameter read as unsigned (counts above 32767), else Number(i).
  double UnsignedNumber(size_t i = 0) const;
  // kChar: the strings, each with trailing blanks and NULs removed. A one-dimensional parameter is
  // one string. Empty for other types.
  std::vector<std::string> Strings() const;
  // The first string, or "" when there is none.
  std::string String() const;

  static C3dParameter Int16s(std::string name, std::vector<int16_t> values,
                             std::vector<int> dimensions = {});
  static C3dParameter Floats(std::string name, std::vector<float> values,
                             std::vector<int> dimensions = {});
  // Strings padded with blanks to the longest (at least 1), dimensions {length, count}; a single
  // string with `scalar` is stored one-dimensional {length}.
  static C3dParameter Strings(std::string name, const std::vector<std::string>& values,
                              bool scalar = false);
};

struct C3dGroup {
  std::string name;
  int id = 0;  // positive; parameters refer to their group by it
  bool locked = false;
  std::string description;
  std::vector<C3dParameter> parameters;

  // Case-insensitive lookup; nullptr when absent.
  const C3dParameter* Find(std::string_view parameter) const;
  C3dParameter* Find(std::string_view parameter);
};

// One of the (up to 18) events of the header.
struct C3dEvent {
  float time_s = 0.0f;
  bool displayed = false;
  std::string label;  // up to 4 characters
};

// One point sample, in the file's units. residual < 0 marks a missing sample (its coordinates are
// whatever the file holds); 0 a filled (interpolated) one; > 0 the reconstruction's residual.
struct C3dPoint {
  float x = 0.0f, y = 0.0f, z = 0.0f;
  float residual = -1.0f;
  uint8_t camera_mask = 0;  // bit i set when camera i (0..6) saw the point
  bool Valid() const { return residual >= 0.0f; }
};

struct C3dFile {
  C3dProcessor processor = C3dProcessor::kIntel;
  // Header values. scale < 0 means float storage of the point and analog data; for integer storage
  // it converts the stored integers to the file's units.
  float scale = -0.1f;
  float frame_rate_hz = 0.0f;  // header frame rate (POINT:RATE is the parameter form)
  int first_frame = 1;         // 1-based frame number of the first frame (beyond 65535 from TRIAL)
  int max_interpolation_gap = 0;
  std::vector<C3dEvent> events;  // header events, at most 18

  std::vector<C3dGroup> groups;  // the parameter tree, in file order

  int num_frames = 0;
  int num_points = 0;
  int num_analog_channels = 0;
  int analog_samples_per_frame = 0;  // analog samples per channel per point frame
  // points[frame * num_points + point].
  std::vector<C3dPoint> points;
  // Analog samples as stored (integers for integer files, unsigned when ANALOG:FORMAT is
  // "UNSIGNED"), not yet scaled: analog[(frame * analog_samples_per_frame + sample) *
  // num_analog_channels + channel]. AnalogValue() gives them in ANALOG:UNITS.
  std::vector<float> analog;

  // Blocks after the point and analog data that another group's DATA_START points at (the ROTATION
  // group of Theia3D files), kept verbatim in the file's byte order. trailing_block is the 1-based
  // block where they started; the writer moves them and updates those DATA_START parameters.
  std::vector<uint8_t> trailing_data;
  int trailing_block = 0;

  // Fallbacks a tolerant read took (see docs/c3d.md); not written.
  std::vector<std::string> warnings;

  bool float_storage() const { return scale < 0.0f; }

  // Case-insensitive lookups; nullptr when absent.
  const C3dGroup* FindGroup(std::string_view group) const;
  C3dGroup* FindGroup(std::string_view group);
  const C3dParameter* Find(std::string_view group, std::string_view parameter) const;
  // Adds or replaces GROUP:NAME (creating the group), keeping the old description and lock when
  // replacing. Returns the stored parameter.
  C3dParameter& Set(std::string_view group, C3dParameter parameter);

  // GROUP:BASE, GROUP:BASE2, GROUP:BASE3 … concatenated (the continuation convention for more than
  // 255 entries).
  std::vector<std::string> StringsWithContinuations(std::string_view group,
                                                    std::string_view base) const;
  // num_points labels (POINT:LABELS and continuations), "" where the file has none.
  std::vector<std::string> PointLabels() const;
  // num_analog_channels labels (ANALOG:LABELS and continuations).
  std::vector<std::string> AnalogLabels() const;
  // POINT:UNITS trimmed, "mm" when absent or empty.
  std::string PointUnits() const;
  // POINT:RATE when present and positive, else the header rate (Hz).
  double PointRateHz() const;

  const C3dPoint& Point(int frame, int point) const {
    return points[static_cast<size_t>(frame) * num_points + point];
  }
  // An analog sample in ANALOG:UNITS: (stored - OFFSET[c]) * SCALE[c] * GEN_SCALE (missing scale
  // parameters count as 1, a missing offset as 0). Looks the parameters up at each call: use
  // AnalogChannelValues() for whole channels.
  double AnalogValue(int frame, int sample, int channel) const;
  // Every sample of one analog channel in ANALOG:UNITS, in time order (num_frames *
  // analog_samples_per_frame values, at ANALOG:RATE). SCALE2, OFFSET2 … continue past 255 channels.
  std::vector<double> AnalogChannelValues(int channel) const;
};

// Parses a C3D file held in memory. `name_for_errors` names it in InputError messages, which give
// the byte offset ("byte N") of what is wrong. Never allocates more than the input's size
// justifies.
C3dFile ParseC3d(std::span<const uint8_t> bytes, const std::string& name_for_errors);
// Reads a C3D file; throws InputError naming the file and the byte on bad input.
C3dFile ReadC3d(const std::filesystem::path& path);
// The file's bytes in its processor type and storage. POINT:DATA_START and the header pointers are
// set from the layout; counts come from the C3dFile's fields. Throws std::invalid_argument when the
// data do not match the counts or a value cannot be stored (a parameter too long, a NaN coordinate
// in a valid sample, an integer overflow).
std::vector<uint8_t> SerializeC3d(const C3dFile& file);
// Writes SerializeC3d(file) atomically (a half-written file never replaces `path`).
void WriteC3d(const std::filesystem::path& path, const C3dFile& file);

// The points as MarkerTrajectories in metres (POINT:UNITS "mm", "cm" or "m"; InputError for other
// units). Missing samples are NaN with residual -1; residuals are converted to metres; camera masks
// kept. rate_hz from PointRateHz(); first_frame is the file's 1-based first frame. Labels come from
// POINT:LABELS (and continuations), "P<n>" (1-based) where a label is empty.
MarkerTrajectories C3dToTrajectories(const C3dFile& file);
// A C3D of the trajectories: Intel, float storage, millimetres (POINT:UNITS "mm"), POINT:SCALE
// -max(0.01, largest residual in mm / 255) so that residuals keep their resolution; takes longer
// than 65535 frames are written as current writers do (header frame fields saturate, POINT:FRAMES
// as a float, TRIAL:ACTUAL_START_FIELD / ACTUAL_END_FIELD as two 16-bit words).
C3dFile C3dFromTrajectories(const MarkerTrajectories& trajectories);
// The largest residual, in mm, of the trajectories' valid samples (0 when none), from which
// C3dFromTrajectories sets POINT:SCALE. Throws std::invalid_argument for a valid sample that is
// not finite.
float C3dMaxResidualMm(const MarkerTrajectories& trajectories);
// C3dFromTrajectories's file without its samples, for `num_frames` frames of the trajectories'
// labels, rate and first frame (their samples are not read) whose largest valid residual is
// max_residual_mm: what a streaming writer that knows the take's count writes before the frames.
C3dFile C3dMetadataFromTrajectories(const MarkerTrajectories& trajectories, int num_frames,
                                    float max_residual_mm);

// Metres per unit of POINT:UNITS ("mm", "cm" or "m"); InputError for other units.
double C3dPointMetresPerUnit(const C3dFile& file);

MarkerTrajectories ReadC3dTrajectories(const std::filesystem::path& path);
void WriteC3dTrajectories(const std::filesystem::path& path,
                          const MarkerTrajectories& trajectories);

}  // namespace hamilton
