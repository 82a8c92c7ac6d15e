#pragma once
// How the cameras frame the scene, as pure functions of the bodies' positions (no GL, no state;
// CameraRig composes them frame by frame):
//
//   bodies of each sample in the look-ahead window   framedBodies()   vehicles, payload, load
//     -> one bounding sphere over the window         boundingSphere()
//     -> smoothed over simulated time                smoothSphere()    grows fast, shrinks slowly
//     -> clamped so the vehicle stays big enough     constrainSphere() and still holding every
//                                                                      body of the frame itself
//     -> the camera pose that fits it                poseForSphere()   eye, target, fov / height
//
// The fitted sphere fills a centred circle of kFrameRadiusFraction of the image's smaller side,
// which at 16:9 stays clear of the HUD's corner panels (top-left panel, top-right names,
// bottom-left legend). The vehicle's drawn diameter is then at least kMinVehicleFraction of the
// image height (43 px at 720p) wherever it is in the sphere, as long as the bodies of one frame fit
// in a sphere of maxFramedRadius_m (a payload up to ~3 m at the default 60 deg field of view).

#include <Eigen/Core>
#include <span>
#include <vector>

#include "engine/SimSample.hpp"
#include "render/SceneInfo.hpp"

namespace slungsim {

/// A sphere: a body's drawn extent, or what a camera frames.
struct Ball {
  Eigen::Vector3d centre_W = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
};

/// The vehicle drawn about its CoM reaches an arm plus a rotor disc's radius (0.42 arm):
/// 1.45 arm lengths (0.232 m for the paper's 0.16 m arms).
inline constexpr double kVehicleRadiusArms = 1.45;
/// The framed sphere fits a centred circle of this fraction of the image's smaller side (radius).
inline constexpr double kFrameRadiusFraction = 0.42;
/// The vehicle's drawn diameter is kept at least this fraction of the image height. 6 % is
/// 43 px at 720p: the body, four arms and rotor discs stay distinguishable (a rotor disc is
/// ~12 px), where the 15-30 px vehicles were specks.
inline constexpr double kMinVehicleFraction = 0.06;
/// The framed sphere is at least this many arm lengths in radius (0.8 m): some ground and sky
/// around a hovering vehicle, about the old chase view's size.
inline constexpr double kMinFramedRadiusArms = 5.0;

double vehicleRadius_m(const SceneInfo& scene);

/// What the cameras keep in frame for one sample, appended to `out`: every vehicle (radius
/// vehicleRadius_m), every point of the payload as drawn (render/PayloadShape.hpp: hinge, chain
/// joints, a slack cable's curve) and the load (its drawn radius `mass_radius_m`). Non-finite
/// positions are left out.
void appendFramedBodies(const SimSample& sample, const SceneInfo& scene, double mass_radius_m,
                        std::vector<Ball>& out);

/// A sphere holding every ball: the centre of their bounding box, the radius to the farthest ball
/// surface (exact for one or two balls, within sqrt(3) of the smallest sphere otherwise; what
/// matters here is that it is deterministic and continuous in the positions). Empty: radius 0.
Ball boundingSphere(std::span<const Ball> balls);

/// The smallest sphere holding both.
Ball mergeSpheres(const Ball& a, const Ball& b);

/// What sizes a sphere on screen.
struct FramingLens {
  int width_px = 1280, height_px = 720;
  double fov_deg = 60.0;          ///< perspective: vertical field of view
  bool orthographic = false;      ///< side-ortho
  double min_ortho_height_m = 2;  ///< side-ortho: the view is at least this high
};

/// The largest framed radius at which a vehicle of `vehicle_radius_m` anywhere in the sphere is
/// drawn at least kMinVehicleFraction of the image height across: perspective, at depth up to
/// D + r with D = r / sin(theta) (poseForSphere), 2 r_v f / (D + r) >= m H; orthographic,
/// 2 r_v H / h >= m H with h = r / kFrameRadiusFraction.
double maxFramedRadius_m(double vehicle_radius_m, const FramingLens& lens);

/// First-order smoothing of the framed sphere over `dt_s` of simulated time: the centre with
/// time constant tau_s, the radius growing with tau_s / 2 and shrinking with 3 tau_s (a zoom
/// out that the look-ahead asks for comes early; a zoom in waits). The first frame: `target`.
Ball smoothSphere(const Ball& previous, const Ball& target, double dt_s, double tau_s);

/// The sphere to frame: `target` with its radius at most `max_radius_m` and at least
/// `min_radius_m`, then grown (up to max_radius_m) and moved as little as needed to hold `must`
/// (this frame's bodies: never out of frame, even if that makes the radius exceed the maximum).
Ball constrainSphere(const Ball& target, const Ball& must, double min_radius_m,
                     double max_radius_m);

/// A camera pose: eye, target, the vertical field of view (perspective) or the visible height
/// (orthographic).
struct CameraPose {
  Eigen::Vector3d eye_W = Eigen::Vector3d::Zero(), target_W = Eigen::Vector3d::Zero();
  double fov_deg = 60.0;
  double ortho_height_m = 2.0;
};

/// Looks at the sphere's centre from direction `from_W` (unit, target towards the eye) and backs
/// off until the sphere fits the centred circle of radius rho = kFrameRadiusFraction min(W, H):
/// perspective at D = r / sin(theta), tan(theta) = rho / f, f = H / (2 tan(fov / 2)) (the
/// sphere's tangent cone); orthographic with h = max(min height, r H / rho), the eye r + 2 m away.
CameraPose poseForSphere(const Ball& sphere, const Eigen::Vector3d& from_W,
                         const FramingLens& lens);

}  // namespace slungsim
