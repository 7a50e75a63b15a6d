// Depth sensor noise for synthetic scenes: none, plain Gaussian, or a Kinect V1
// (structured light) model with projector shadows, ragged edges, depth-
// dependent axial noise, disparity quantisation, range limits and dropouts.
//
// Everything here is a pure function of its arguments: the input image is not
// changed, and the same seed gives the same output bytes with any standard
// library (random numbers come from raw std::mt19937_64 words only).
//
// Sources: Nguyen, Izadi, Lovell, "Modeling Kinect Sensor Noise for Improved 3D
// Reconstruction and Tracking" (3DIMPVT 2012) for the axial and lateral sigma;
// Khoshelham & Elberink 2012 and the libfreenect sources for the geometry
// (0.075 m baseline, 1/8 px disparity steps, 0.8-4 m range).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <opencv2/core/mat.hpp>

#include "binpick/core/camera.hpp"
#include "binpick/core/depth_image.hpp"

namespace binpick::synth {

/// Which noise apply_depth_noise adds.
enum class NoiseModel {
  kNone,      ///< an exact copy
  kGaussian,  ///< z += N(0, gaussian_sigma_m) on valid pixels (as add_gaussian_noise)
  kKinectV1,  ///< the structured-light model described at apply_depth_noise
};

/// "none", "gaussian" or "kinect_v1".
const char* to_string(NoiseModel model);
/// The model named by to_string's spelling (exact, lower case); nullopt otherwise.
std::optional<NoiseModel> noise_model_from_string(const std::string& name);

/// Parameters of the noise models. The defaults are a Kinect V1.
struct KinectNoiseConfig {
  /// The model to apply.
  NoiseModel model = NoiseModel::kKinectV1;
  /// kGaussian only: standard deviation [m], in [0, 1]. The default is the
  /// Kinect V1 axial sigma at 1.3 m, head-on.
  double gaussian_sigma_m = 0.0027;
  /// IR camera to projector distance [m], in (0, 1]. The projector sits at +x
  /// of the IR camera (camera frame: x right in the image), same orientation.
  double baseline_m = 0.075;
  /// Focal length used for disparity quantisation [px], in (0, 100000]: the
  /// Kinect IR camera's, which differs from the registered depth's fx.
  double disparity_focal_px = 580.0;
  /// Disparity steps per pixel, in [1, 1024]: 8 means 1/8 px steps.
  double subpixel = 8.0;
  /// Nearest depth the sensor reports [m], in [0, 100); nearer reads 0.
  double min_range_m = 0.8;
  /// Farthest depth the sensor reports [m], in (min_range_m, 100]; farther reads 0.
  double max_range_m = 4.0;
  /// Chance that a valid pixel is independently dropped (reads 0), in [0, 1].
  double dropout_probability = 0.002;
  /// Lateral edge noise band [px], in [0, 8]: a pixel whose centre lies within
  /// this distance of a depth edge may take the depth from across the edge,
  /// the edge being shifted by N(0, kinect_lateral_sigma_px). 0 turns it off.
  double lateral_edge_px = 2.0;
  /// Depth jump between 4-neighbours that makes a depth edge [m], in (0, 10].
  double edge_jump_m = 0.02;
  /// Invalidate pixels the projector cannot light (shadows beside depth edges).
  bool projector_shadows = true;
  /// kKinectV1 only: the axial sigma (step 4) times this, in [0, 5]: a
  /// sensor noisier or quieter than the model's (the cell's uncertainty band).
  double axial_scale = 1.0;

  /// Throws std::invalid_argument naming the first offending field.
  void validate() const;
};

/// Returns a noisy copy of `depth` (metres, 0 or NaN invalid) as seen with
/// intrinsics `K`; `depth` is unchanged. The same seed gives the same bytes.
/// kNone returns an exact copy (NaN stays NaN); kGaussian and kKinectV1 write
/// 0 for every invalid output pixel (negative or infinite input counts as
/// invalid). kKinectV1, in order: surface angle from depth gradients;
/// projector shadows; lateral edge noise; axial noise; disparity
/// quantisation; range limits and dropouts (details in kinect_noise.cpp).
/// Throws std::invalid_argument for an invalid config or intrinsics, or when
/// the image is not K.height x K.width.
DepthImage apply_depth_noise(const KinectNoiseConfig& config, const DepthImage& depth, const Intrinsics& K,
                             std::uint64_t seed);

/// uint16 millimetres, 0 = invalid: what libfreenect's FREENECT_DEPTH_MM
/// gives. Rounds to the nearest mm; invalid pixels and values that round above
/// 65535 mm (65.535 m) read 0.
cv::Mat1w to_freenect_mm(const DepthImage& depth);

/// Kinect V1 axial (along the ray) noise sigma [m] at depth z [m] on a surface
/// at angle theta [rad, in [0, pi/2)] between its normal and the viewing ray
/// (Nguyen et al. 2012): 0.0012 + 0.0019 (z - 0.4)^2 + (0.0001 / sqrt(z))
/// theta^2 / (pi/2 - theta)^2. About 2.7 mm at 1.3 m head-on.
double kinect_axial_sigma_m(double z_m, double surface_angle_rad);

/// Kinect V1 lateral (edge position) noise sigma [px] at surface angle theta
/// [rad, in [0, pi/2)] (Nguyen et al. 2012): 0.8 + 0.035 theta / (pi/2 - theta).
double kinect_lateral_sigma_px(double surface_angle_rad);

/// Depth step [m] between neighbouring quantised disparities at depth z [m]:
/// z^2 / (disparity_focal_px * baseline_m) / subpixel (4.86 mm at 1.3 m with
/// the defaults).
double kinect_quantisation_step_m(const KinectNoiseConfig& config, double z_m);

}  // namespace binpick::synth
