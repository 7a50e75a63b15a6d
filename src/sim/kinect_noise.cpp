#include "binpick/sim/kinect_noise.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <opencv2/core/utility.hpp>
#include <vector>

#include "binpick/sim/synthetic_scene.hpp"

// The Kinect V1 model (apply_depth_noise with NoiseModel::kKinectV1), step by
// step. Input pixels that are 0, NaN, negative or infinite are invalid and read
// 0 throughout. Each step reads only the previous step's values (step 3 defers
// its writes), so the result does not depend on scan order.
//
// 1. Surface angle theta: the angle between a pixel's surface normal and its
//    viewing ray. The normal is the cross product of two tangents, each from
//    the pixel's 3D point to a 4-neighbour's (back-projected with K), taking in
//    each direction the neighbour with the smaller depth jump so that a depth
//    edge does not tilt the normal of the surface on either side. Without a
//    neighbour on the same surface (jump > edge_jump_m) theta is 0. Theta is
//    clamped to 1.48 rad (85 deg), where the Nguyen term is already ~2 cm, so
//    the model stays finite at grazing angles.
//
// 2. Projector shadows. The projector sits baseline_m along +x of the IR
//    camera with the same orientation, so epipolar lines are image rows: the
//    projector ray to a pixel's point stays in that pixel's row. A point at
//    (u, z) lies on projector column u_p = u - fx b / z (fx of K: this is
//    geometry, not quantisation). Along one projector ray, u = u_p + fx b / z,
//    so the nearer a point the larger its u: an occluder always lies at larger
//    u than the points it shadows. Scanning a row from right to left and
//    keeping the smallest projector column of a lit pixel's left edge seen so
//    far, a pixel whose u_p exceeds it is in shadow: the projector ray to it
//    passes behind (below, in 2.5D: what the camera cannot see is taken as
//    solid) a surface the camera sees to its right. So shadows fall on the -x
//    side (left in the image) of a near object, away from the projector: at a
//    box standing on the floor, a strip of floor left of the box, w = fx b
//    (1/z_top - 1/z_floor) px wide (9.1 px for a 30 cm box 1.3 m below a
//    Kinect, 0.7 px for 3 cm; sampled on pixels, round(w)), and none on its
//    right.
//
// 3. Lateral edge noise. A depth edge lies between two 4-neighbours of the
//    clean image that differ by more than edge_jump_m (or where one is
//    invalid). Each pixel whose centre lies within lateral_edge_px of an edge
//    (k - 0.5 px for the k-th pixel from it; the nearest edge, directions in
//    the order +u, -u, +v, -v) draws the edge's shift s ~ N(0,
//    kinect_lateral_sigma_px(theta)); if s > k - 0.5 the edge has moved past
//    the pixel, which takes the step-2 value from across the edge (a depth or
//    a shadow). Each pixel draws on its own, so edges come out ragged as a
//    Kinect's do; with sigma 0.8 px an edge pixel changes side 27% of the time.
//    Holes in the input (invalid pixels) have edges too, and grow or shrink.
//
// 4. Axial noise: z += N(0, kinect_axial_sigma_m(z, theta)), theta being the
//    angle of the surface the pixel now shows.
//
// 5. Disparity quantisation: in steps of 1/subpixel px the disparity is
//    k = round(f b subpixel / z) (halves up), and z = f b subpixel / k, with
//    f = disparity_focal_px (the IR camera's: the sensor quantises raw
//    disparity, before registration). Same as d = f b / z, d_q = round(d s) /
//    s, z = f b / d_q.
//
// 6. Range and dropouts: depths outside [min_range_m, max_range_m] read 0,
//    then each remaining valid pixel reads 0 with dropout_probability.
//
// Random numbers: steps 3, 4 and 6 draw from their own sub-streams of the seed,
// so e.g. a different dropout probability leaves the axial noise unchanged.
// Only raw std::mt19937_64 words are used (the standard distributions are
// implementation defined), normals by the ziggurat method. Step 3 draws for
// pixels near edges only, step 4 once per pixel, step 6 once per dropout (the
// gaps between dropouts are geometric). Steps 1, 4 and 5 run in single
// precision, branch-free, so that GCC vectorises them: a 640 x 480 frame
// takes a few milliseconds.

namespace binpick::synth {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Grazing-angle clamp for theta (about 85 deg), see step 1.
constexpr double kMaxSurfaceAngleRad = 1.48;

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

// lo <= v <= hi (lo < v when lo_open); NaN and infinities fail.
void check_field(const char* field, double v, double lo, double hi, bool lo_open = false) {
  const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
  require(ok, std::string("kinect noise config: ") + field + " must be in " + (lo_open ? "(" : "[") + number(lo) +
                  ", " + number(hi) + "], got " + number(v));
}

// ---------------------------------------------------------------------------
// Row blocks. The per-pixel steps run over fixed blocks of rows in
// parallel (OpenCV's thread pool: cv::setNumThreads(1) keeps it on the
// calling thread, as a trial running one simulation per core should), and
// every random step draws from its own stream per block, so the bytes do not
// depend on the number of threads or the order the blocks run in.
constexpr int kRowsPerBlock = 16;

template <typename Body>
void for_row_blocks(int rows, const Body& body) {
  const int blocks = (rows + kRowsPerBlock - 1) / kRowsPerBlock;
  cv::parallel_for_(cv::Range(0, blocks), [&](const cv::Range& range) {
    for (int b = range.start; b < range.end; ++b) {
      body(b * kRowsPerBlock, std::min(rows, (b + 1) * kRowsPerBlock), b);
    }
  });
}

// ---------------------------------------------------------------------------
// Portable random numbers, as in synthetic_scene.cpp: raw mt19937_64 words.

// A seed for sub-stream `stream` of `seed` (SplitMix64 finaliser).
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

enum Stream : std::uint64_t { kLateralStream = 1, kAxialStream = 2, kDropoutStream = 3 };

// Tables of the ziggurat method (Marsaglia & Tsang 2000, 128 layers) for the
// standard normal. Layer i spans [0, x[i]] (layer 0, the base, is stretched
// to x[0] = v / f(r) to include the tail's area); inner[i] is the fraction of
// it under the curve whatever the height, f[i] = exp(-x_i^2 / 2) at its lower
// edge.
struct ZigguratTables {
  static constexpr int kLayers = 128;
  static constexpr double kR = 3.442619855899;            // start of the tail
  static constexpr double kV = 9.91256303526217e-3;       // area of each layer
  double x[kLayers] = {};
  double inner[kLayers] = {};
  double f[kLayers] = {};
  float x_f[kLayers] = {};      // x and inner in single precision, for fill_normals
  float inner_f[kLayers] = {};

  ZigguratTables() {
    double xn = kR;
    double prev = kR;
    const double q = kV / std::exp(-0.5 * xn * xn);
    inner[0] = xn / q;
    inner[1] = 0.0;
    x[0] = q;
    x[kLayers - 1] = xn;
    f[0] = 1.0;
    f[kLayers - 1] = std::exp(-0.5 * xn * xn);
    for (int i = kLayers - 2; i >= 1; --i) {
      xn = std::sqrt(-2.0 * std::log(kV / xn + std::exp(-0.5 * xn * xn)));
      inner[i + 1] = xn / prev;
      prev = xn;
      f[i] = std::exp(-0.5 * xn * xn);
      x[i] = xn;
    }
    for (int i = 0; i < kLayers; ++i) {
      x_f[i] = static_cast<float>(x[i]);
      inner_f[i] = static_cast<float>(inner[i]);
    }
  }
};

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1) from the top 53 bits of one word.
  double uniform01() { return static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0); }

  /// Standard normal by the ziggurat method: one 32-bit half word per draw
  /// 98.8% of the time (7 bits layer, 1 sign, 24 magnitude; the original's
  /// layer bits doubled as magnitude bits, which correlates the two), against
  /// two words, a log and a sqrt per pair for Box-Muller. Exact but for the
  /// 24-bit magnitude (steps of 2e-7 sigma).
  double normal(const ZigguratTables& t) {
    for (;;) {
      const std::uint32_t w = next32();
      double x = 0.0;
      if (first_try(w, t, x) || second_try(w, t, x)) return x;
    }
  }

  /// Fills out[0, n) with standard normals, the ziggurat again, in bulk: the
  /// words first, then every sample's fast path without branches, then the
  /// 1.2% that need the slow path, in order. Twice as fast as n calls of
  /// normal() (other numbers, same distribution).
  void fill_normals(float* out, int n, const ZigguratTables& t) {
    const int pairs = (n + 1) / 2;
    words_.resize(static_cast<std::size_t>(pairs));
    for (std::uint64_t& w : words_) w = engine_();
    buffer_.resize(static_cast<std::size_t>(2 * pairs));
    float* b = buffer_.data();
    int slow = 0;
    for (int k = 0; k < pairs; ++k) {
      const std::uint64_t w = words_[k];
      slow += fast_path(static_cast<std::uint32_t>(w), t, b[2 * k]);
      slow += fast_path(static_cast<std::uint32_t>(w >> 32), t, b[2 * k + 1]);
    }
    if (slow > 0) {
      for (int j = 0; j < n; ++j) {
        if (!std::isnan(b[j])) continue;
        const auto w = static_cast<std::uint32_t>(words_[j >> 1] >> (32 * (j & 1)));
        double x = 0.0;
        b[j] = static_cast<float>(second_try(w, t, x) ? x : normal(t));
      }
    }
    std::copy(b, b + n, out);
  }

 private:
  // first_try without branches, in single precision (u has 24 bits, so is
  // exact): writes the sample, or NaN when the fast path rejects it (then
  // returns 1).
  static int fast_path(std::uint32_t w, const ZigguratTables& t, float& out) {
    const auto i = static_cast<std::size_t>(w & 127u);
    const float u = static_cast<float>(w >> 8) * (1.0f / 16777216.0f);
    const float x = u * t.x_f[i];
    std::uint32_t bits = 0;
    std::memcpy(&bits, &x, sizeof bits);
    bits |= (w << 24) & 0x80000000u;  // bit 7 of w: the sign
    const int rejected = u < t.inner_f[i] ? 0 : 1;
    bits |= 0u - static_cast<std::uint32_t>(rejected);  // all ones: a NaN
    std::memcpy(&out, &bits, sizeof out);
    return rejected;
  }

  // The ziggurat's fast path: the sample lies in its layer's inner box.
  static bool first_try(std::uint32_t w, const ZigguratTables& t, double& x) {
    const int i = static_cast<int>(w & 127u);
    const double u = static_cast<double>(w >> 8) * (1.0 / 16777216.0);  // [0, 1), 24 bits
    x = ((w >> 7) & 1u) != 0 ? -u * t.x[i] : u * t.x[i];
    return u < t.inner[i];
  }

  // The slow path for a sample the fast path rejected: the tail (layer 0) or
  // the wedge between the inner box and the curve. False: draw afresh.
  bool second_try(std::uint32_t w, const ZigguratTables& t, double& x) {
    const int i = static_cast<int>(w & 127u);
    const bool negative = ((w >> 7) & 1u) != 0;
    if (i == 0) {
      // Beyond r (Marsaglia 1964): r + a with a exponential, accepted with
      // probability exp(-a^2 / 2).
      double a = 0.0, b = 0.0;
      do {
        a = -std::log(1.0 - uniform01()) / ZigguratTables::kR;
        b = -std::log(1.0 - uniform01());
      } while (b + b < a * a);
      x = negative ? -(ZigguratTables::kR + a) : ZigguratTables::kR + a;
      return true;
    }
    const double u = static_cast<double>(w >> 8) * (1.0 / 16777216.0);
    const double ax = u * t.x[i];
    x = negative ? -ax : ax;
    return t.f[i] + uniform01() * (t.f[i - 1] - t.f[i]) < std::exp(-0.5 * ax * ax);
  }

  // 32 random bits: the two halves of one word, low half first.
  std::uint32_t next32() {
    if (have_half_) {
      have_half_ = false;
      return half_;
    }
    const std::uint64_t word = engine_();
    half_ = static_cast<std::uint32_t>(word >> 32);
    have_half_ = true;
    return static_cast<std::uint32_t>(word);
  }

  std::mt19937_64 engine_;
  bool have_half_ = false;
  std::uint32_t half_ = 0;
  std::vector<std::uint64_t> words_;  // fill_normals' buffers, kept between calls
  std::vector<float> buffer_;
};

// 1/sqrt(x) for x >= 0 in plain float arithmetic: the classic bit-level
// first guess, then three Newton steps (relative error 1.5e-7, about float
// rounding). std::sqrt may set errno, which keeps GCC from vectorising a loop
// that calls it; the hot loops below use this instead. Finite (huge) at x = 0.
float rsqrt(float x) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &x, sizeof bits);
  bits = 0x5f375a86u - (bits >> 1);
  float y = 0.0f;
  std::memcpy(&y, &bits, sizeof y);
  for (int i = 0; i < 3; ++i) y = y * (1.5f - 0.5f * x * y * y);
  return y;
}

// cond ? a : b on the bits. With -ftrapping-math (the default) GCC will not
// turn a float ?: whose arms it has filled with arithmetic into a select, so a
// loop using ?: does not vectorise; this one does.
float pick(bool cond, float a, float b) {
  std::uint32_t ia = 0, ib = 0;
  std::memcpy(&ia, &a, sizeof ia);
  std::memcpy(&ib, &b, sizeof ib);
  const std::uint32_t mask = 0u - static_cast<std::uint32_t>(cond);
  const std::uint32_t r = (ia & mask) | (ib & ~mask);
  float out = 0.0f;
  std::memcpy(&out, &r, sizeof out);
  return out;
}

// acos(x) for x in [0, 1] (Abramowitz & Stegun 4.4.46: 2e-8 rad; 4e-7 rad in
// float), in plain arithmetic: libm's acos took a third of the frame time, and
// this gives the same bits with every libm.
float acos_unit(float x) {
  const float p =
      1.5707963050f +
      x * (-0.2145988016f +
           x * (0.0889789874f +
                x * (-0.0501743046f +
                     x * (0.0308918810f + x * (-0.0170881256f + x * (0.0066700901f + x * -0.0012624911f))))));
  const float s = 1.0f - x;
  return s * rsqrt(s) * p;  // sqrt(1 - x) p
}

// The angle terms of the Nguyen model are functions of theta / (pi/2 - theta);
// steps 3 and 4 use this ratio, computed once per pixel in step 1.
double angle_ratio(double theta) { return theta / (0.5 * kPi - theta); }

double axial_sigma(double z_m, double ratio) {
  return 0.0012 + 0.0019 * (z_m - 0.4) * (z_m - 0.4) + (0.0001 / std::sqrt(z_m)) * ratio * ratio;
}

double lateral_sigma(double ratio) { return 0.8 + 0.035 * ratio; }

// A depth image with a one-pixel border of zeros (invalid), so that every
// pixel has four neighbours to look at without bounds checks.
class PaddedDepth {
 public:
  // `depth` with every invalid pixel (0, NaN, negative, infinite) set to 0,
  // so later steps test validity with z > 0.
  explicit PaddedDepth(const DepthImage& depth) : data_(depth.rows + 2, depth.cols + 2, 0.0f) {
    for (int v = 0; v < depth.rows; ++v) {
      const float* in = depth[v];
      float* o = row(v);
      for (int u = 0; u < depth.cols; ++u) o[u] = is_valid_depth(in[u]) ? in[u] : 0.0f;
    }
  }
  /// Pixel (0, v); valid for u in [-1, cols] and v in [-1, rows].
  float* row(int v) { return data_[v + 1] + 1; }
  const float* row(int v) const { return data_[v + 1] + 1; }
  /// The image without the border (a view).
  DepthImage image() const { return data_(cv::Rect(1, 1, data_.cols - 2, data_.rows - 2)); }

 private:
  cv::Mat1f data_;
};

// Step 1: theta / (pi/2 - theta) per pixel, theta clamped; 0 where invalid or
// undetermined. In single precision (plenty for an angle), branch-free so that
// it vectorises: this step was a third of the frame time.
//
// Along each axis the pixel takes, of its two neighbours, the one on the same
// surface (jump <= edge_jump_m) with the smaller jump. With x = (u - cx) / fx
// and y = (v - cy) / fy, the tangent to it along +u is t_u = (x d + a, y d, d)
// (d the depth change along +u, a = z_neighbour / fx), along +v it is t_v =
// (x e, y e + b, e) (b = z_neighbour / fy). Their cross product is
// n = (-d b, -a e, x d b + y a e + a b) and n . (x, y, 1) = a b, so
// cos theta = a b / (|n| |(x, y, 1)|): the cross product of neighbouring 3D
// points, worked out once on paper.
cv::Mat1f surface_angle_ratios(const PaddedDepth& z, int W, int H, const Intrinsics& K, float jump) {
  cv::Mat1f ratio(H, W, 0.0f);
  const auto inv_fx = static_cast<float>(1.0 / K.fx);
  const auto inv_fy = static_cast<float>(1.0 / K.fy);
  const auto max_theta = static_cast<float>(kMaxSurfaceAngleRad);
  const auto half_pi = static_cast<float>(0.5 * kPi);
  std::vector<float> ray_x(static_cast<std::size_t>(W));
  for (int u = 0; u < W; ++u) ray_x[u] = static_cast<float>((u - K.cx) / K.fx);
  for_row_blocks(H, [&](int v_begin, int v_end, int) {
  for (int v = v_begin; v < v_end; ++v) {
    const float* row = z.row(v);
    const float* above = z.row(v - 1);
    const float* below = z.row(v + 1);
    const auto y = static_cast<float>((v - K.cy) / K.fy);
    float* out = ratio[v];
    for (int u = 0; u < W; ++u) {
      const float zc = row[u];
      // Along u.
      const float d_next = row[u + 1] - zc;
      const float d_prev = zc - row[u - 1];
      const bool ok_next = (row[u + 1] > 0.0f) & (std::abs(d_next) <= jump);
      const bool ok_prev = (row[u - 1] > 0.0f) & (std::abs(d_prev) <= jump);
      const bool take_next = ok_next & (!ok_prev | (std::abs(d_next) <= std::abs(d_prev)));
      const float d = pick(take_next, d_next, d_prev);
      const float a = pick(take_next, row[u + 1], row[u - 1]) * inv_fx;
      // Along v.
      const float e_next = below[u] - zc;
      const float e_prev = zc - above[u];
      const bool ok_below = (below[u] > 0.0f) & (std::abs(e_next) <= jump);
      const bool ok_above = (above[u] > 0.0f) & (std::abs(e_prev) <= jump);
      const bool take_below = ok_below & (!ok_above | (std::abs(e_next) <= std::abs(e_prev)));
      const float e = pick(take_below, e_next, e_prev);
      const float b = pick(take_below, below[u], above[u]) * inv_fy;

      const float x = ray_x[u];
      const float nx = d * b;
      const float ny = a * e;
      const float nz = x * d * b + y * a * e + a * b;
      const float nn = (nx * nx + ny * ny + nz * nz) * (1.0f + x * x + y * y);
      const float c0 = a * b * rsqrt(nn);
      const float c = pick(c0 < 1.0f, c0, 1.0f);
      const float theta0 = acos_unit(c);
      const float theta = pick(theta0 < max_theta, theta0, max_theta);
      const bool ok = (zc > 0.0f) & (ok_next | ok_prev) & (ok_below | ok_above);
      out[u] = pick(ok, theta / (half_pi - theta), 0.0f);
    }
  }
  });
  return ratio;
}

// Step 2: zeroes, in `lit` (a copy of the clean image), the pixels the
// projector cannot light. A lit pixel stands for a patch one pixel wide, so it
// blocks the projector from its left edge (u - 0.5) on. That edge's projector
// column takes the disparity halfway to the left neighbour on the same surface
// (1/z is linear in u on a plane), so a smooth surface shadows itself exactly
// when it turns away from the projector (disparity rising by more than 1 px per
// px); at a depth edge it takes the pixel's own. A straight edge's shadow,
// w = fx b (1/z_near - 1/z_far) px wide, then comes out round(w) px wide (where
// in its pixel the edge lies is lost in the image); comparing centres alone
// would give floor(w), half a pixel narrower on average, and a 0.7 px shadow
// would never show.
void cast_projector_shadows(const PaddedDepth& clean, DepthImage& lit, double shift_px_m, float jump) {
  const int W = lit.cols;
  const auto shift = static_cast<float>(shift_px_m);
  for_row_blocks(lit.rows, [&](int v_begin, int v_end, int) {
  std::vector<float> disparity(static_cast<std::size_t>(W) + 1);  // [u + 1]: pixel u's, 0 if invalid
  for (int v = v_begin; v < v_end; ++v) {
    const float* z = clean.row(v);
    float* out = lit[v];
    // The divisions first, in a loop that vectorises.
    for (int u = -1; u < W; ++u) disparity[u + 1] = pick(z[u] > 0.0f, shift / z[u], 0.0f);
    double min_left = std::numeric_limits<double>::infinity();  // over lit pixels to the right
    for (int u = W - 1; u >= 0; --u) {
      if (!(z[u] > 0.0f)) continue;
      const double d = disparity[u + 1];
      const double up = u - d;  // projector column of the pixel centre
      if (up > min_left) {
        out[u] = 0.0f;  // the ray from the projector passes behind a surface at larger u
        continue;
      }
      const bool same_surface = z[u - 1] > 0.0f && std::abs(z[u - 1] - z[u]) <= jump;
      min_left = std::min(min_left, u - 0.5 - (same_surface ? 0.5 * (d + disparity[u]) : d));
    }
  }
  });
}

// Branch-free, so the loops building the edge maps vectorise.
bool is_edge(float a, float b, float jump) {
  const bool va = a > 0.0f;
  const bool vb = b > 0.0f;
  return (va != vb) | (va & (std::abs(a - b) > jump));
}

// Step 3, in place on `lit` (step 2's image): pixels near edges of `clean`
// move across them; `ratio` follows, with the angle ratio of the surface each
// pixel now shows.
void lateral_edge_noise(const PaddedDepth& clean, DepthImage& lit, cv::Mat1f& ratio, const KinectNoiseConfig& config,
                        std::uint64_t seed) {
  // The k-th pixel from an edge has its centre k - 0.5 px from it.
  const int reach = static_cast<int>(std::floor(config.lateral_edge_px + 0.5));
  if (reach < 1) return;
  const int H = lit.rows;
  const int W = lit.cols;
  const auto jump = static_cast<float>(config.edge_jump_m);

  // right(v, u): an edge between (u, v) and (u + 1, v); down(v, u): between
  // (u, v) and (u, v + 1). Stored with a border of `reach` zeros, so pixel (u,
  // v) is at [v + reach][u + reach] and lookups need no bounds checks.
  const int R = reach;
  cv::Mat1b right(H + 2 * R, W + 2 * R, static_cast<unsigned char>(0));
  cv::Mat1b down(H + 2 * R, W + 2 * R, static_cast<unsigned char>(0));
  for_row_blocks(H, [&](int v_begin, int v_end, int) {
    for (int v = v_begin; v < v_end; ++v) {
      const float* z = clean.row(v);
      const float* next = clean.row(v + 1);
      unsigned char* er = right[v + R] + R;
      unsigned char* ed = down[v + R] + R;
      for (int u = 0; u + 1 < W; ++u) er[u] = is_edge(z[u], z[u + 1], jump) ? 1 : 0;
      if (v + 1 < H) {
        for (int u = 0; u < W; ++u) ed[u] = is_edge(z[u], next[u], jump) ? 1 : 0;
      }
    }
  });

  // Which pixels change, and from where; applied after the scan, so every
  // pixel reads step 2's values.
  struct Move {
    int u, v, from_u, from_v;
  };
  const ZigguratTables tables;
  std::vector<std::vector<Move>> block_moves(static_cast<std::size_t>((H + kRowsPerBlock - 1) / kRowsPerBlock));
  for_row_blocks(H, [&](int v_begin, int v_end, int block) {
  std::vector<Move>& moves = block_moves[static_cast<std::size_t>(block)];
  Random rng(derive_seed(derive_seed(seed, kLateralStream), static_cast<std::uint64_t>(block)));
  std::vector<unsigned char> near(static_cast<std::size_t>(W));
  for (int v = v_begin; v < v_end; ++v) {
    // Pass 1 (branch-free, vectorises): is any edge within reach?
    std::fill(near.begin(), near.end(), static_cast<unsigned char>(0));
    for (int k = 1; k <= R; ++k) {
      const unsigned char* r0 = right[v + R] + R + k - 1;  // edge k - 1 px to the right
      const unsigned char* r1 = right[v + R] + R - k;      // edge k px to the left
      const unsigned char* d0 = down[v + R + k - 1] + R;
      const unsigned char* d1 = down[v + R - k] + R;
      for (int u = 0; u < W; ++u) near[u] = static_cast<unsigned char>(near[u] | r0[u] | r1[u] | d0[u] | d1[u]);
    }
    // Pass 2: the nearest edge, k steps in direction (du, dv), for those pixels.
    for (int u = 0; u < W; ++u) {
      if (near[u] == 0) continue;
      int k_found = 0, du = 0, dv = 0;
      for (int k = 1; k <= R && k_found == 0; ++k) {
        if (right(v + R, u + R + k - 1)) {
          du = 1;
        } else if (right(v + R, u + R - k)) {
          du = -1;
        } else if (down(v + R + k - 1, u + R)) {
          dv = 1;
        } else if (down(v + R - k, u + R)) {
          dv = -1;
        }
        if (du != 0 || dv != 0) k_found = k;
      }
      const double shift = lateral_sigma(ratio(v, u)) * rng.normal(tables);
      if (shift > k_found - 0.5) moves.push_back({u, v, u + k_found * du, v + k_found * dv});
    }
  }
  });
  std::vector<Move> moves;
  for (const auto& m : block_moves) moves.insert(moves.end(), m.begin(), m.end());
  // Every source is read before any pixel is written.
  std::vector<std::pair<float, float>> taken(moves.size());
  for (std::size_t i = 0; i < moves.size(); ++i) {
    taken[i] = {lit(moves[i].from_v, moves[i].from_u), ratio(moves[i].from_v, moves[i].from_u)};
  }
  for (std::size_t i = 0; i < moves.size(); ++i) {
    lit(moves[i].v, moves[i].u) = taken[i].first;
    ratio(moves[i].v, moves[i].u) = taken[i].second;
  }
}

// Steps 4 to 6, in place, in single precision like the output (z = f b s / k
// is one float division, so one rounding).
void axial_quantise_range_dropout(DepthImage& z, const cv::Mat1f& ratio, const KinectNoiseConfig& config,
                                  std::uint64_t seed) {
  // Quantised disparity [1/subpixel px] = fb_steps / z.
  const auto fb_steps = static_cast<float>(config.disparity_focal_px * config.baseline_m * config.subpixel);
  const auto min_range = static_cast<float>(config.min_range_m);
  const auto max_range = static_cast<float>(config.max_range_m);
  constexpr float kMaxSteps = 1073741824.0f;  // 2^30: keeps the int conversion defined
  const ZigguratTables tables;
  const double p = config.dropout_probability;
  const double log_keep = std::log1p(-p);  // -inf for p = 1: every gap is 0
  const auto axial_scale = static_cast<float>(config.axial_scale);
  for_row_blocks(z.rows, [&](int v_begin, int v_end, int block) {
  Random axial(derive_seed(derive_seed(seed, kAxialStream), static_cast<std::uint64_t>(block)));
  std::vector<float> noise(static_cast<std::size_t>(z.cols));
  for (int v = v_begin; v < v_end; ++v) {
    // One draw per pixel, valid or not, so a pixel's noise does not depend on
    // which others are valid; drawn first so the loop below vectorises.
    axial.fill_normals(noise.data(), z.cols, tables);
    float* row = z[v];
    const float* r = ratio[v];
    for (int u = 0; u < z.cols; ++u) {
      const float z0 = row[u];
      // Step 4: kinect_axial_sigma_m, from the angle ratio.
      const float sigma =
          0.0012f + 0.0019f * (z0 - 0.4f) * (z0 - 0.4f) + 0.0001f * r[u] * r[u] * rsqrt(z0);
      const float zn = z0 + axial_scale * sigma * noise[u];
      // Step 5: k = round(f b s / z), halves up, by truncation.
      const float x = fb_steps / zn;
      const float x_safe = pick(x > 0.0f, pick(x < kMaxSteps, x, kMaxSteps), 0.0f);
      const auto k = static_cast<float>(static_cast<std::int32_t>(x_safe + 0.5f));
      const float zq = fb_steps / k;
      // Step 6, range.
      const bool ok = (z0 > 0.0f) & (zn > 0.0f) & (k > 0.0f) & (zq >= min_range) & (zq <= max_range);
      row[u] = pick(ok, zq, 0.0f);
    }
  }

  // Step 6, dropouts: the number of valid pixels kept before the next dropped
  // one is geometric, floor(log U / log(1 - p)) with U in (0, 1], so only the
  // dropouts cost random numbers. Kept in a double: for tiny p the gap can
  // exceed any integer type, and then simply never runs out.
  if (p <= 0.0) return;
  Random rng(derive_seed(derive_seed(seed, kDropoutStream), static_cast<std::uint64_t>(block)));
  const auto gap = [&]() {
    const double lu = std::log(1.0 - rng.uniform01());  // <= 0
    return lu == 0.0 ? 0.0 : std::floor(lu / log_keep);
  };
  double skip = gap();
  for (int v = v_begin; v < v_end; ++v) {
    float* row = z[v];
    for (int u = 0; u < z.cols; ++u) {
      if (!(row[u] > 0.0f)) continue;
      if (skip <= 0.0) {
        row[u] = 0.0f;
        skip = gap();
      } else {
        skip -= 1.0;
      }
    }
  }
  });
}

DepthImage kinect_v1(const KinectNoiseConfig& config, const DepthImage& depth, const Intrinsics& K,
                     std::uint64_t seed) {
  const PaddedDepth clean(depth);
  const auto jump = static_cast<float>(config.edge_jump_m);
  cv::Mat1f ratio = surface_angle_ratios(clean, depth.cols, depth.rows, K, jump);
  DepthImage lit = clean.image().clone();
  if (config.projector_shadows) cast_projector_shadows(clean, lit, K.fx * config.baseline_m, jump);
  lateral_edge_noise(clean, lit, ratio, config, seed);
  axial_quantise_range_dropout(lit, ratio, config, seed);
  return lit;
}

}  // namespace

const char* to_string(NoiseModel model) {
  switch (model) {
    case NoiseModel::kNone:
      return "none";
    case NoiseModel::kGaussian:
      return "gaussian";
    case NoiseModel::kKinectV1:
      return "kinect_v1";
  }
  return "unknown";
}

std::optional<NoiseModel> noise_model_from_string(const std::string& name) {
  for (const NoiseModel m : {NoiseModel::kNone, NoiseModel::kGaussian, NoiseModel::kKinectV1}) {
    if (name == to_string(m)) return m;
  }
  return std::nullopt;
}

void KinectNoiseConfig::validate() const {
  require(model == NoiseModel::kNone || model == NoiseModel::kGaussian || model == NoiseModel::kKinectV1,
          "kinect noise config: model must be none, gaussian or kinect_v1");
  check_field("gaussian_sigma_m", gaussian_sigma_m, 0.0, 1.0);
  check_field("baseline_m", baseline_m, 0.0, 1.0, true);
  check_field("disparity_focal_px", disparity_focal_px, 0.0, 100000.0, true);
  check_field("subpixel", subpixel, 1.0, 1024.0);
  check_field("min_range_m", min_range_m, 0.0, 100.0);
  check_field("max_range_m", max_range_m, 0.0, 100.0, true);
  require(min_range_m < max_range_m, "kinect noise config: min_range_m (" + number(min_range_m) +
                                         ") must be less than max_range_m (" + number(max_range_m) + ")");
  check_field("dropout_probability", dropout_probability, 0.0, 1.0);
  check_field("lateral_edge_px", lateral_edge_px, 0.0, 8.0);
  check_field("edge_jump_m", edge_jump_m, 0.0, 10.0, true);
  check_field("axial_scale", axial_scale, 0.0, 5.0);
}

DepthImage apply_depth_noise(const KinectNoiseConfig& config, const DepthImage& depth, const Intrinsics& K,
                             std::uint64_t seed) {
  config.validate();
  K.validate();
  require(depth.rows == K.height && depth.cols == K.width,
          "apply_depth_noise: depth image is " + std::to_string(depth.cols) + " x " + std::to_string(depth.rows) +
              " but the intrinsics are " + std::to_string(K.width) + " x " + std::to_string(K.height));
  switch (config.model) {
    case NoiseModel::kNone:
      return depth.clone();
    case NoiseModel::kGaussian: {
      // The same numbers as add_gaussian_noise, so --noise-sigma and this
      // model agree byte for byte.
      DepthImage out = PaddedDepth(depth).image().clone();
      add_gaussian_noise(out, config.gaussian_sigma_m, seed);
      return out;
    }
    case NoiseModel::kKinectV1:
      return kinect_v1(config, depth, K, seed);
  }
  return depth.clone();  // unreachable: validate() checked the model
}

cv::Mat1w to_freenect_mm(const DepthImage& depth) {
  cv::Mat1w out(depth.rows, depth.cols, static_cast<unsigned short>(0));
  for (int v = 0; v < depth.rows; ++v) {
    const float* in = depth[v];
    unsigned short* o = out[v];
    for (int u = 0; u < depth.cols; ++u) {
      if (!is_valid_depth(in[u])) continue;
      const double mm = std::floor(static_cast<double>(in[u]) * 1000.0 + 0.5);  // nearest, halves up
      if (mm <= 65535.0) o[u] = static_cast<unsigned short>(mm);
    }
  }
  return out;
}

double kinect_axial_sigma_m(double z_m, double surface_angle_rad) {
  return axial_sigma(z_m, angle_ratio(surface_angle_rad));
}

double kinect_lateral_sigma_px(double surface_angle_rad) { return lateral_sigma(angle_ratio(surface_angle_rad)); }

double kinect_quantisation_step_m(const KinectNoiseConfig& config, double z_m) {
  return z_m * z_m / (config.disparity_focal_px * config.baseline_m) / config.subpixel;
}

}  // namespace binpick::synth
