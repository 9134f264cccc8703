#include "reconstruct/blobs/blob_detector.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "core/error.h"

namespace hamilton {

namespace {

#if defined(__SSE2__)
// True when one of the 64 bytes at p is >= threshold (t1 holds threshold - 1 in every byte).
inline bool Any64(const uint8_t* p, __m128i t1) {
  const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
  const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 16));
  const __m128i c = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 32));
  const __m128i d = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 48));
  const __m128i m = _mm_subs_epu8(_mm_max_epu8(_mm_max_epu8(a, b), _mm_max_epu8(c, d)), t1);
  return _mm_movemask_epi8(_mm_cmpeq_epi8(m, _mm_setzero_si128())) != 0xFFFF;
}

// Bit i set when p[i] >= threshold, for 64 bytes.
inline uint64_t Mask64(const uint8_t* p, __m128i t1) {
  uint64_t mask = 0;
  for (int o = 0; o < 64; o += 16) {
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + o));
    const __m128i below = _mm_cmpeq_epi8(_mm_subs_epu8(v, t1), _mm_setzero_si128());
    mask |= static_cast<uint64_t>(static_cast<uint16_t>(~_mm_movemask_epi8(below))) << o;
  }
  return mask;
}
#endif

// Appends the runs of pixels >= threshold of one row. Dark stretches are skipped 64 bytes at a
// time; bright chunks are turned into runs from their bit mask.
void RowRuns(const uint8_t* p, int width, int y, int threshold, std::vector<BlobRun>* runs) {
  int start = -1;
  int x = 0;
#if defined(__SSE2__)
  const __m128i t1 = _mm_set1_epi8(static_cast<char>(threshold - 1));
  for (; x + 64 <= width; x += 64) {
    if (!Any64(p + x, t1)) {
      if (start >= 0) {
        runs->push_back({y, start, x});
        start = -1;
      }
      continue;
    }
    const uint64_t mask = Mask64(p + x, t1);
    int pos = 0;  // bits below pos are consumed
    while (pos < 64) {
      if (start >= 0) {
        const uint64_t zeros = ~mask & (~0ull << pos);
        if (zeros == 0) break;
        const int end = __builtin_ctzll(zeros);
        runs->push_back({y, start, x + end});
        start = -1;
        pos = end;
      } else {
        const uint64_t ones = mask & (~0ull << pos);
        if (ones == 0) break;
        pos = __builtin_ctzll(ones);
        start = x + pos;
      }
    }
  }
#endif
  for (; x < width; ++x) {
    if (p[x] >= threshold) {
      if (start < 0) start = x;
    } else if (start >= 0) {
      runs->push_back({y, start, x});
      start = -1;
    }
  }
  if (start >= 0) runs->push_back({y, start, width});
}

struct Workspace {
  std::vector<BlobRun> runs;
  std::vector<int> row_begin;  // runs of row y: [row_begin[y], row_begin[y + 1])
  std::vector<int> parent;
  std::vector<int> labels;
  std::vector<int> order;        // run indices sorted by label
  std::vector<int> label_begin;  // runs of label l: order[label_begin[l] .. label_begin[l + 1])
  std::vector<uint8_t> mask;     // per window pixel: 0 free, 1 own component, 2 another one
};

int Find(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// Runs and their component labels (8-connectivity), labels in order of first appearance.
int Label(const cv::Mat& gray, int threshold, Workspace* ws) {
  std::vector<BlobRun>& runs = ws->runs;
  runs.clear();
  ws->row_begin.resize(gray.rows + 1);
  for (int y = 0; y < gray.rows; ++y) {
    ws->row_begin[y] = static_cast<int>(runs.size());
    RowRuns(gray.ptr<uint8_t>(y), gray.cols, y, threshold, &runs);
  }
  ws->row_begin[gray.rows] = static_cast<int>(runs.size());
  const int n = static_cast<int>(runs.size());
  std::vector<int>& parent = ws->parent;
  parent.resize(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (int y = 1; y < gray.rows; ++y) {
    int j = ws->row_begin[y - 1];
    const int prev_end = ws->row_begin[y];
    for (int i = ws->row_begin[y]; i < ws->row_begin[y + 1]; ++i) {
      const BlobRun& a = runs[i];
      // Run b of the row above touches a (8-connected) when b.x1 >= a.x0 and b.x0 <= a.x1.
      while (j < prev_end && runs[j].x1 < a.x0) ++j;
      for (int k = j; k < prev_end && runs[k].x0 <= a.x1; ++k) {
        const int ra = Find(parent, i), rb = Find(parent, k);
        if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
      }
    }
  }
  std::vector<int>& labels = ws->labels;
  labels.assign(n, -1);
  int count = 0;
  for (int i = 0; i < n; ++i) {
    const int root = Find(parent, i);
    labels[i] = root == i ? count++ : labels[root];  // roots come first: they are the minima
  }
  return count;
}

struct Moments {
  double w = 0, x = 0, y = 0, xx = 0, yy = 0, xy = 0, peak = 0;
  int area = 0;  // own pixels >= threshold
  void Add(double weight, double px, double py) {
    w += weight;
    x += weight * px;
    y += weight * py;
    xx += weight * px * px;
    yy += weight * py * py;
    xy += weight * px * py;
  }
  Eigen::Vector2d Mean() const { return Eigen::Vector2d(x / w, y / w); }
  // Covariance eigenvalues (major, minor) and the major axis.
  void Axes(double* major, double* minor, Eigen::Vector2d* axis) const {
    const Eigen::Vector2d m = Mean();
    const double cxx = xx / w - m.x() * m.x(), cyy = yy / w - m.y() * m.y();
    const double cxy = xy / w - m.x() * m.y();
    const double half_trace = 0.5 * (cxx + cyy);
    const double root = std::sqrt(0.25 * (cxx - cyy) * (cxx - cyy) + cxy * cxy);
    *major = half_trace + root;
    *minor = half_trace - root;
    const double angle = 0.5 * std::atan2(2.0 * cxy, cxx - cyy);
    *axis = Eigen::Vector2d(std::cos(angle), std::sin(angle));
  }
  double AxisRatio() const {
    double major, minor;
    Eigen::Vector2d axis;
    Axes(&major, &minor, &axis);
    return major > 0.0 && minor > 0.0 ? std::sqrt(minor / major) : 0.0;
  }
  double Radius() const { return peak > 0.0 && w > 0.0 ? std::sqrt(w / (M_PI * peak)) : 0.0; }
};

// The window of one component: its pixels, the mask of who owns them, and the background.
struct Window {
  cv::Rect box;
  double background = 0.0;
};

void MarkWindow(const Workspace& ws, int label, const cv::Rect& box, std::vector<uint8_t>* mask) {
  mask->assign(static_cast<size_t>(box.width) * box.height, 0);
  for (int y = box.y; y < box.y + box.height; ++y) {
    for (int i = ws.row_begin[y]; i < ws.row_begin[y + 1]; ++i) {
      const BlobRun& r = ws.runs[i];
      const int x0 = std::max(r.x0, box.x), x1 = std::min(r.x1, box.x + box.width);
      if (x0 >= x1) continue;
      const uint8_t owner = ws.labels[i] == label ? 1 : 2;
      uint8_t* m = mask->data() + static_cast<size_t>(y - box.y) * box.width;
      std::fill(m + (x0 - box.x), m + (x1 - box.x), owner);
    }
  }
}

// Mean of the window's outer ring where no component lies.
double RingBackground(const cv::Mat& gray, const cv::Rect& box, const std::vector<uint8_t>& mask) {
  double sum = 0.0;
  int n = 0;
  for (int r = 0; r < box.height; ++r) {
    const uint8_t* row = gray.ptr<uint8_t>(box.y + r) + box.x;
    const uint8_t* m = mask.data() + static_cast<size_t>(r) * box.width;
    const bool edge_row = r == 0 || r == box.height - 1;
    for (int c = 0; c < box.width; c += (edge_row || c == box.width - 1) ? 1 : box.width - 1) {
      if (m[c] == 0) {
        sum += row[c];
        ++n;
      }
      if (box.width == 1) break;
    }
  }
  return n > 0 ? sum / n : 0.0;
}

// Weighted moments of the window (pixels of other components left out). With `axis` set, only
// the pixels whose projection on it (about `origin`) is below (side 0) or above (side 1) `cut`.
Moments WindowMoments(const cv::Mat& gray, const cv::Rect& box, const std::vector<uint8_t>& mask,
                      double background, const Eigen::Vector2d* axis = nullptr,
                      const Eigen::Vector2d& origin = {}, double cut = 0.0, int side = 0) {
  Moments m;
  double peak = 0.0;
  for (int r = 0; r < box.height; ++r) {
    const uint8_t* row = gray.ptr<uint8_t>(box.y + r) + box.x;
    const uint8_t* own = mask.data() + static_cast<size_t>(r) * box.width;
    const double py = box.y + r;
    for (int c = 0; c < box.width; ++c) {
      if (own[c] == 2) continue;
      const double px = box.x + c;
      if (axis) {
        const double p = (px - origin.x()) * axis->x() + (py - origin.y()) * axis->y();
        if ((p >= cut) != (side == 1)) continue;
      }
      const double w = row[c] - background;
      m.Add(w, px, py);
      if (own[c] == 1) {
        ++m.area;
        peak = std::max(peak, w);
      }
    }
  }
  m.peak = peak;
  return m;
}

bool SizeOk(const Moments& m, const BlobOptions& options) {
  const double radius = m.Radius();
  return m.w > 0.0 && radius >= options.min_radius_px && radius <= options.max_radius_px;
}

// Two touching discs: 2-means along the major axis, accepted when the component has a waist at
// the cut (narrower than 0.6 x the halves' equivalent diameters) and both halves are round.
bool TrySplit(const cv::Mat& gray, const cv::Rect& box, const std::vector<uint8_t>& mask,
              double background, const Moments& whole, const BlobOptions& options,
              std::vector<Centroid>* out) {
  double major, minor;
  Eigen::Vector2d axis;
  whole.Axes(&major, &minor, &axis);
  const Eigen::Vector2d origin = whole.Mean();
  // Projections of the own pixels on the axis, weighted.
  double cut = 0.0;
  for (int iteration = 0; iteration < 10; ++iteration) {
    double s[2] = {0, 0}, w[2] = {0, 0};
    for (int r = 0; r < box.height; ++r) {
      const uint8_t* row = gray.ptr<uint8_t>(box.y + r) + box.x;
      const uint8_t* own = mask.data() + static_cast<size_t>(r) * box.width;
      for (int c = 0; c < box.width; ++c) {
        if (own[c] != 1) continue;
        const double p = (box.x + c - origin.x()) * axis.x() + (box.y + r - origin.y()) * axis.y();
        const int k = p >= cut ? 1 : 0;
        s[k] += (row[c] - background) * p;
        w[k] += row[c] - background;
      }
    }
    if (w[0] <= 0.0 || w[1] <= 0.0) return false;
    cut = 0.5 * (s[0] / w[0] + s[1] / w[1]);
  }
  int waist = 0;
  for (int r = 0; r < box.height; ++r) {
    const uint8_t* own = mask.data() + static_cast<size_t>(r) * box.width;
    for (int c = 0; c < box.width; ++c) {
      if (own[c] != 1) continue;
      const double p = (box.x + c - origin.x()) * axis.x() + (box.y + r - origin.y()) * axis.y();
      if (std::abs(p - cut) < 0.5) ++waist;
    }
  }
  Moments half[2];
  for (int k = 0; k < 2; ++k) {
    half[k] = WindowMoments(gray, box, mask, background, &axis, origin, cut, k);
    if (!SizeOk(half[k], options) || half[k].AxisRatio() < options.min_axis_ratio) return false;
  }
  const double diameter = 2.0 * std::sqrt(std::min(half[0].area, half[1].area) / M_PI);
  if (waist >= 0.6 * diameter) return false;
  for (const Moments& h : half) out->push_back({h.Mean(), h.Radius()});
  return true;
}

}  // namespace

std::string BlobOptions::Check() const {
  if (threshold < 1 || threshold > 255) return "threshold must be in [1, 255]";
  if (min_area_px < 1 || max_area_px < min_area_px) return "need 1 <= min_area_px <= max_area_px";
  if (!(min_radius_px >= 0.0 && max_radius_px >= min_radius_px))
    return "need 0 <= min_radius_px <= max_radius_px";
  if (!(min_axis_ratio >= 0.0 && min_axis_ratio <= 1.0)) return "min_axis_ratio must be in [0, 1]";
  if (window_grow_px < 0 || window_grow_px > 50) return "window_grow_px must be in [0, 50]";
  return "";
}

int LabelRuns(const cv::Mat& gray8, int threshold, std::vector<BlobRun>* runs,
              std::vector<int>* labels) {
  CheckArgument(gray8.type() == CV_8UC1, "LabelRuns: the image must be CV_8UC1");
  CheckArgument(threshold >= 1 && threshold <= 255, "LabelRuns: threshold must be in [1, 255]");
  Workspace ws;
  const int count = Label(gray8, threshold, &ws);
  *runs = std::move(ws.runs);
  *labels = std::move(ws.labels);
  return count;
}

std::vector<Centroid> DetectBlobs(const cv::Mat& gray8, const BlobOptions& options,
                                  BlobSummary* summary) {
  CheckArgument(gray8.type() == CV_8UC1, "DetectBlobs: the image must be CV_8UC1");
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "BlobOptions: " + problem);
  thread_local Workspace ws;
  BlobSummary local;
  BlobSummary& s = summary ? *summary : local;
  s = BlobSummary{};
  const int count = Label(gray8, options.threshold, &ws);
  s.components = count;
  // Bounding box and area per component.
  struct Box {
    int x0 = INT32_MAX, y0 = INT32_MAX, x1 = -1, y1 = -1, area = 0;
  };
  std::vector<Box> boxes(count);
  for (size_t i = 0; i < ws.runs.size(); ++i) {
    const BlobRun& r = ws.runs[i];
    Box& b = boxes[ws.labels[i]];
    b.x0 = std::min(b.x0, r.x0);
    b.x1 = std::max(b.x1, r.x1);
    b.y0 = std::min(b.y0, r.y);
    b.y1 = std::max(b.y1, r.y + 1);
    b.area += r.x1 - r.x0;
  }
  const cv::Rect image(0, 0, gray8.cols, gray8.rows);
  const int g = options.window_grow_px;
  std::vector<Centroid> centroids;
  for (int label = 0; label < count; ++label) {
    const Box& b = boxes[label];
    if (b.area < options.min_area_px || b.area > options.max_area_px) {
      ++s.rejected_size;
      continue;
    }
    const cv::Rect grown(b.x0 - g, b.y0 - g, b.x1 - b.x0 + 2 * g, b.y1 - b.y0 + 2 * g);
    const cv::Rect box = grown & image;
    if (box != grown && !options.keep_border_blobs) {
      ++s.rejected_border;
      continue;
    }
    MarkWindow(ws, label, box, &ws.mask);
    const double background = RingBackground(gray8, box, ws.mask);
    const Moments m = WindowMoments(gray8, box, ws.mask, background);
    if (!SizeOk(m, options) && m.AxisRatio() >= options.min_axis_ratio) {
      ++s.rejected_size;
      continue;
    }
    if (m.w > 0.0 && m.AxisRatio() >= options.min_axis_ratio) {
      centroids.push_back({m.Mean(), m.Radius()});
      ++s.accepted;
      continue;
    }
    if (options.split_merged && m.w > 0.0 &&
        TrySplit(gray8, box, ws.mask, background, m, options, &centroids)) {
      ++s.split;
      s.accepted += 2;
      continue;
    }
    ++s.rejected_shape;
  }
  return centroids;
}

}  // namespace hamilton
