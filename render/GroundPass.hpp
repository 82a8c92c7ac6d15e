#pragma once
// The ground plane (procedural grid, axes, fog, shadow blobs, contact rings: shaders/plane.frag)
// and the x–z backdrop of the side views. Programs from the one source with parts compiled in:
// the shadow blobs (GROUND_SHADOWS), the fog (GROUND_FOG), the contact rings (GROUND_RINGS).
// llvmpipe pays for whatever is compiled in at every pixel, so the rings are compiled in only
// while a body touches the ground, the blobs only inside their screen rectangle and the fog only
// in the rows that see ground beyond where it begins; elsewhere they leave the pixel exactly as
// it is. The ground quad is drawn in scissored cells, each by the program it needs: pixel for
// pixel the full shader (tests/render/GroundVariantTest.cpp).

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

  static constexpr float kFogStart_m = 40.0f, kFogEnd_m = 220.0f;  ///< fog from .. to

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
  std::array<int, 2> fogRows(const Camera& cam, double ground_z_m) const;
  void drawSplitGround(const Plane& p, const std::array<int, 4>& blob_rect,
                       const std::array<int, 2>& fog_rows, const Camera& cam,
                       const Eigen::Matrix4f& vp);
  std::array<Eigen::Vector4f, 2> shadowBlobs(const SimSample& s) const;
  std::array<Eigen::Vector4f, 2> contactRings(const SimSample& s) const;

  SceneInfo scene_;
  double mass_radius_m_;
  int width_px_, height_px_;
  bool full_shader_;
  ShaderProgram bare_, fog_, shadows_, shadows_fog_, full_;
  GlVertexArray vao_ = makeVertexArray();
};

}  // namespace slungsim
