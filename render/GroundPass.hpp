#pragma once
// The ground plane (procedural grid, axes, fog, shadow blobs, contact rings: shaders/plane.frag)
// and the x–z backdrop of the side views. Three programs from the one source: bare, with the
// shadow blobs (GROUND_SHADOWS) and with blobs and rings (GROUND_RINGS); llvmpipe pays for
// whatever is compiled in at every pixel, so the rings are compiled in only while a body touches
// the ground and the blobs only inside their screen rectangle (the rest of the ground, where
// they round away, is drawn by the bare program under scissors). Pixel for pixel the full shader
// (tests/render/GroundVariantTest.cpp).

#include <Eigen/Core>
#include <array>

#include "render/Camera.hpp"
#include "render/GlHandle.hpp"
#include "render/SceneFrame.hpp"
#include "render/SceneInfo.hpp"
#include "render/ShaderProgram.hpp"

namespace slungsim {

class GroundPass {
 public:
  /// full_shader: blobs and rings over the whole ground in every frame (the reference).
  GroundPass(const SceneInfo& scene, double mass_radius_m, int width_px, int height_px,
             bool full_shader);
  /// Draws the ground (depth-tested and written) into the bound framebuffer; the triangles.
  long draw(const SceneFrame& f, const Camera& cam, const Eigen::Matrix4f& vp);

  /// The distance from a blob of strength w, in blob radii, beyond which plane.frag's
  /// 1 - w exp(-2.5 d^2) rounds to 1.0 in float (2.66 for the strongest blob, w = 0.55).
  static double blobReach(double w);

 private:
  /// One plane quad: centre, axes, half size, colour, shadow blobs and rings.
  struct Plane {
    Eigen::Vector3d origin, u, v;
    double half;
    Eigen::Vector3f base;
    bool blobs;
    std::array<Eigen::Vector4f, 2> blob_data, rings;
  };
  void drawPlane(ShaderProgram& prog, const Plane& p, const Camera& cam, const Eigen::Matrix4f& vp);
  std::array<int, 4> blobRect(const Camera& cam, const std::array<Eigen::Vector4f, 2>& blobs,
                              double ground_z_m) const;
  void drawSplitGround(const Plane& p, const std::array<int, 4>& rect, const Camera& cam,
                       const Eigen::Matrix4f& vp);
  std::array<Eigen::Vector4f, 2> shadowBlobs(const SimSample& s) const;
  std::array<Eigen::Vector4f, 2> contactRings(const SimSample& s) const;

  SceneInfo scene_;
  double mass_radius_m_;
  int width_px_, height_px_;
  bool full_shader_;
  ShaderProgram bare_, shadows_, full_;
  GlVertexArray vao_ = makeVertexArray();
};

}  // namespace slungsim
