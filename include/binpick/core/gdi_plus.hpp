// GDI+: stage 5 with the metric gripper in place of the paper's index.
//
// The paper's GDI looks at two bands of pixels at +-l_v / 2 from the palm,
// l_v = 30 px whatever the object's depth and size. GDI+ keeps stages 1-4 (a
// cluster's centre and axis) and asks, in metres at the palm's depth, what
// the real fingers will meet:
//
//   - the fingers' footprint: finger_thickness_m along the closing line by
//     the gripper's finger_width_m across it, seen through the intrinsics at the palm depth;
//   - where each finger can go down: walking out from the palm along the
//     closing line, the first footprint whose highest tenth of pixels lies
//     insertion_depth_m below the palm point, or for an object lower than
//     that, its height less floor_noise_m (the floor beside it): the
//     object's edge as the finger sees it, below a ball's equator rather
//     than at its cap. Both edges within half the stroke less edge_slack_m
//     (a pad at full opening, that far past an edge), or no grasp: the
//     object is too wide along this line for the stroke;
//   - the palm moves to the middle of the two edges (the 2F-85's fingers
//     close symmetrically: an off-centre object is pushed by the first
//     finger to touch it), and the gripper opens to their span plus
//     opening_margin_m, at most its stroke, as the trial's attempt opens it
//     for a planned opening;
//   - how deep the fingers can go there: the free depth under each open
//     finger's footprint, at most insertion_depth_m;
//   - room beside the fingers: how far beyond each open finger's outer face
//     nothing rises above the fingertips' level, up to side_clearance_m (the
//     arm's and the depth's errors; a bin wall in view counts as any other
//     obstacle);
//   - the palm (palm_length_m x palm_width_m, palm_height_m above the
//     fingertips) must clear everything under it. (The 76 mm coupling, 132
//     mm above the fingertips, is left out: a neighbour would have to stand
//     12 cm above the target.)
//
// The score is the weakest of the two margins that saturate, each as a share
// of what is wanted: min(depth / insertion_depth_m, room / side_clearance_m),
// in [0, 1]. It is a worst-case margin, not a weighted sum: no weight to
// choose, and a grasp is as good as its tightest finger. Both closing
// directions are tried, across the cluster's axis (the paper's) and along it;
// the better is kept (the paper's on a tie).
#pragma once

#include <limits>

#include <opencv2/core/types.hpp>

#include "binpick/core/camera.hpp"
#include "binpick/core/depth_image.hpp"
#include "binpick/core/gdi.hpp"
#include "binpick/core/gripper.hpp"

namespace binpick {

/// What GDI+ adds to GripperConfig (whose finger_width_m, max_opening_m and
/// max_finger_depth_m it uses): the cell's fingers and palm, and the margins
/// wanted. Every field is a physical size; none is fitted.
struct GdiPlusConfig {
  /// A finger's extent along the closing line [m], (0, 0.05]: the cell's
  /// finger link (12 mm) and its pads (8 mm capsules, 2 mm into the link).
  double finger_thickness_m = 0.018;
  double opening_margin_m = 0.02;     ///< opened this much wider than the edges' span [m], [0, 0.1] (the attempt's)
  double min_insertion_m = 0.005;     ///< least depth of a side to squeeze [m], (0, 0.1]
  /// The depth wanted below the palm point [m], [min_insertion_m, 0.1]: the
  /// edge is where a finger gets it, the fingers go that deep, the score is
  /// full where both can.
  double insertion_depth_m = 0.015;
  double side_clearance_m = 0.01;     ///< room wanted beyond each finger [m], (0, 0.1]
  double edge_slack_m = 0.005;        ///< least gap between an edge and a pad at full opening [m], [0, 0.05] (the oracle's)
  /// The floor beside a low object counts as reached this far above it [m],
  /// [0, 0.05]: the Kinect V1's axial noise at 1.3 m is 2.7 mm (1 sigma).
  double floor_noise_m = 0.003;
  double palm_length_m = 0.1;         ///< the palm along the closing line [m], [0, 0.5]
  double palm_width_m = 0.032;        ///< the palm across it [m], [0, 0.5]
  double palm_height_m = 0.072;       ///< the palm's underside above the fingertips [m], [0, 0.5]
  /// Throws std::invalid_argument naming the offending field.
  void validate() const;
};

/// Why a closing line gives no GDI+ grasp.
enum class GdiPlusReject {
  kNone,
  kNoPalmDepth,       ///< no valid depth at the palm
  /// No edge within half the stroke on a side (wider than the stroke, or
  /// nothing stands out at the palm), or the edges farther apart than the
  /// stroke less the opening margin.
  kTooWide,
  kShallow,           ///< an open finger cannot go min_insertion_m deep
  kPalmHits,          ///< something under the palm rises to its underside
};
const char* to_string(GdiPlusReject reason);

/// One closing line, evaluated.
struct GdiPlusEvaluation {
  GdiPlusReject reject = GdiPlusReject::kNoPalmDepth;
  bool valid() const { return reject == GdiPlusReject::kNone; }
  double score = 0.0;             ///< min(depth share, room share) in [0, 1]; -inf when rejected
  cv::Point2d centre;             ///< the palm, moved to the middle of the edges [px]
  double theta_rad = 0.0;         ///< the closing direction, [0, pi)
  double z_centre_m = 0.0;        ///< palm depth at the cluster's centre [m]
  double edge_m[2] = {0.0, 0.0};  ///< each edge's distance from the cluster's centre, -axis then +axis [m]
  double span_m = 0.0;            ///< edge to edge [m]
  double finger_depth_m = 0.0;    ///< how deep both open fingers can go, at most insertion_depth_m [m]
  double room_m = 0.0;            ///< the smaller room beyond an open finger, up to side_clearance_m [m]
  double palm_margin_m = 0.0;     ///< the palm's underside above the highest point under it [m]
  /// The grasp as GDI's rectangle, in pixels at the palm depth: about the
  /// moved palm, opening = span, clearance = margin / 2 + thickness (the open
  /// finger), width = finger width.
  GripperRect rect;
  /// The evaluation as GDI's, for make_grasp and the stage pictures: the
  /// rectangle, the palm depth, both fingers' free depth = finger_depth_m.
  GdiEvaluation as_gdi() const;
};

/// The free depth below `z_palm_m` of the footprint from `from_m` to `to_m`
/// along `axis` (a unit vector in the image) from `centre`, `half_width_m`
/// either side of the line, sampled at least once a pixel at depth z_palm_m
/// [m]: the depth of its highest `share` of valid pixels, less z_palm_m.
/// The fingers' default, a tenth: an obstacle under a tenth of the footprint
/// counts, a few noisy pixels do not (the highest of a Kinect's 80 pixels of
/// floor at 1.3 m reads 7 mm above it, its tenth 3 mm); the palm, 72 mm up,
/// takes the highest pixel (share 0), where a thin post matters and noise
/// does not. +inf when no pixel is valid (nothing seen there: a shadow or a
/// dropout is not an obstacle).
double footprint_free_depth(const Intrinsics& K, const DepthImage& depth, double z_palm_m, const cv::Point2d& centre,
                            const cv::Point2d& axis, double from_m, double to_m, double half_width_m,
                            double share = 0.1);

/// Evaluates the closing line through `centre` along `theta_rad` (one
/// direction; evaluate_gdi_plus_best tries both). `height_m`: the palm
/// point's height above the background (the floor), +inf when not known.
GdiPlusEvaluation evaluate_gdi_plus(const GdiPlusConfig& config, const GripperConfig& gripper, const Intrinsics& K,
                                    const DepthImage& depth, const cv::Point2d& centre, double theta_rad,
                                    double height_m = std::numeric_limits<double>::infinity());

/// The better of the closing lines across (`phi_rad` + pi/2, first) and
/// along `phi_rad`, the cluster's major axis.
GdiPlusEvaluation evaluate_gdi_plus_best(const GdiPlusConfig& config, const GripperConfig& gripper,
                                         const Intrinsics& K, const DepthImage& depth, const cv::Point2d& centre,
                                         double phi_rad, double height_m = std::numeric_limits<double>::infinity());

}  // namespace binpick
