// Pixels of the payload and the ground contact: a bent chain is drawn along the projection of
// its joints (not along the straight rod from the attachment to the load), and the contact
// rings appear on the ground, at its height, exactly while a body touches it.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <optional>
#include <vector>

#include "RenderTestUtil.hpp"
#include "render/OsmesaContext.hpp"
#include "render/SceneRenderer.hpp"

namespace slungsim {
namespace {

constexpr int kW = 480, kH = 270;

double segmentDistance_px(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                          const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

double polylineDistance_px(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& line) {
  double best = 1e300;
  for (std::size_t i = 1; i < line.size(); ++i) {
    best = std::min(best, segmentDistance_px(p, line[i - 1], line[i]));
  }
  return best;
}

std::vector<Eigen::Vector2d> project(const Camera& cam, const std::vector<Eigen::Vector3d>& pts) {
  std::vector<Eigen::Vector2d> out;
  for (const Eigen::Vector3d& p : pts) {
    const auto px = cam.project_px(p);
    EXPECT_TRUE(px) << p.transpose();
    if (px) out.push_back(*px);
  }
  return out;
}

bool cyan(const std::uint8_t* p) {
  return p[0] < 40 && p[1] > 215 && p[2] > 215;
}

Image renderOnce(const SceneInfo& scene, const SimSample& s, const Camera& cam) {
  OsmesaContext ctx(kW, kH);
  SceneRenderer::Options opt;
  opt.width_px = kW;
  opt.height_px = kH;
  opt.antialias = Antialias::None;
  opt.mass_marker = true;
  opt.link_marker = true;
  SceneRenderer renderer(opt, scene);
  SceneFrame frame;
  frame.sample = s;
  renderer.render(frame, cam);
  Image img;
  ctx.readFrame(img);
  return img;
}

/// A chain of four links bowed toward +x in the x–z plane: the straight line from the
/// attachment to the load (x = 0) is 0.45 m from the bow.
SimSample bowedChain() {
  SimSample s = test::makeSample(0.0, {0.0, 0.0, 2.05}, 0.0);
  s.vehicles.front().q_WB = Eigen::Quaterniond::Identity();
  s.body.vehicles.front().R_WB.setIdentity();
  s.aero.vehicles.front().wind_W.setZero();
  s.body.vehicles.front().p_attachment_W = {0.0, 0.0, 2.0};
  const std::vector<Eigen::Vector3d> ends = {
      {0.35, 0.0, 1.75}, {0.45, 0.0, 1.4}, {0.35, 0.0, 1.05}, {0.0, 0.0, 0.8}};
  s.body.links.resize(ends.size());
  Eigen::Vector3d top = s.body.vehicles.front().p_attachment_W;
  for (std::size_t i = 0; i < ends.size(); ++i) {
    s.body.links[i].p_top_W = top;
    s.body.links[i].p_end_W = ends[i];
    s.body.links[i].length_m = (ends[i] - top).norm();
    top = ends[i];
  }
  s.body.p_mass_W = ends.back();
  return s;
}

TEST(PayloadRenderTest, ChainIsDrawnAlongItsJointsNotAlongTheStraightRod) {
  SceneInfo scene = test::makeScene();
  scene.payload_kind = PayloadKind::Chain;
  scene.payload_links = 4;
  scene.rod_length_m = 1.6;
  const SimSample s = bowedChain();
  const Camera cam = Camera::perspective({0.2, -3.0, 1.4}, {0.2, 0.0, 1.4},
                                         Eigen::Vector3d::UnitZ(), 60.0, kW, kH);
  const Image img = renderOnce(scene, s, cam);

  std::vector<Eigen::Vector3d> joints = {s.body.vehicles.front().p_attachment_W};
  for (const LinkKinematics& l : s.body.links) joints.push_back(l.p_end_W);
  const std::vector<Eigen::Vector2d> line = project(cam, joints);
  ASSERT_EQ(line.size(), joints.size());
  const std::vector<Eigen::Vector2d> rod =
      project(cam, {s.body.vehicles.front().p_attachment_W, s.body.p_mass_W});

  int on_line = 0, off_line = 0, near_rod = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      if (!cyan(img.pixel(x, y))) continue;
      const Eigen::Vector2d p(x + 0.5, y + 0.5);
      (polylineDistance_px(p, line) < 3.5 ? on_line : off_line) += 1;
      // Where the straight rod would be, away from its two ends (which the chain shares).
      if (segmentDistance_px(p, rod[0], rod[1]) < 3.0 && (p - rod[0]).norm() > 25.0 &&
          (p - rod[1]).norm() > 25.0) {
        ++near_rod;
      }
    }
  }
  EXPECT_GT(on_line, 150);
  EXPECT_EQ(off_line, 0) << "link pixels away from the projected joints' polyline";
  EXPECT_EQ(near_rod, 0) << "pixels where a straight rod would be drawn";
  // Every link is drawn: along each projected segment a link pixel is never more than 2 px away.
  for (std::size_t i = 1; i < line.size(); ++i) {
    for (int k = 1; k < 10; ++k) {
      const Eigen::Vector2d q = line[i - 1] + (k / 10.0) * (line[i] - line[i - 1]);
      bool found = false;
      for (int dy = -2; dy <= 2 && !found; ++dy) {
        for (int dx = -2; dx <= 2 && !found; ++dx) {
          const int px = static_cast<int>(q.x()) + dx, py = static_cast<int>(q.y()) + dy;
          found = px >= 0 && py >= 0 && px < kW && py < kH && cyan(img.pixel(px, py));
        }
      }
      EXPECT_TRUE(found) << "link " << i << " missing at " << q.transpose();
    }
  }
}

TEST(PayloadRenderTest, TheRodIsStillTheStraightSegment) {
  SimSample s = bowedChain();  // the links say bowed; a rod is drawn hinge -> mass
  const Camera cam = Camera::perspective({0.2, -3.0, 1.4}, {0.2, 0.0, 1.4},
                                         Eigen::Vector3d::UnitZ(), 60.0, kW, kH);
  SceneInfo scene = test::makeScene();
  scene.mass_radius_m = 0.03;
  const Image img = renderOnce(scene, s, cam);
  const std::vector<Eigen::Vector2d> rod =
      project(cam, {s.body.vehicles.front().p_attachment_W, s.body.p_mass_W});
  int on_rod = 0, off_rod = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      if (!cyan(img.pixel(x, y))) continue;
      (segmentDistance_px({x + 0.5, y + 0.5}, rod[0], rod[1]) < 3.0 ? on_rod : off_rod) += 1;
    }
  }
  EXPECT_GT(on_rod, 20);
  EXPECT_EQ(off_rod, 0);
}

/// Pixels that differ between two renders.
std::vector<Eigen::Vector2d> differing(const Image& a, const Image& b) {
  std::vector<Eigen::Vector2d> out;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      if (std::memcmp(a.pixel(x, y), b.pixel(x, y), 3) != 0) out.emplace_back(x + 0.5, y + 0.5);
    }
  }
  return out;
}

/// The projection of the circle of radius r about (x, y) at height z.
std::vector<Eigen::Vector2d> projectedCircle(const Camera& cam, const Eigen::Vector3d& c,
                                             double r) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i <= 96; ++i) {
    const double a = 2.0 * M_PI * i / 96;
    pts.emplace_back(c.x() + r * std::cos(a), c.y() + r * std::sin(a), c.z());
  }
  return project(cam, pts);
}

TEST(PayloadRenderTest, ContactRingsLieOnTheGroundAtItsHeightWhileABodyTouchesIt) {
  SceneInfo scene = test::makeScene();
  scene.ground_enabled = true;
  scene.ground_height_m = 0.5;
  SimSample s = test::makeSample(0.0, {0.0, 0.0, 0.55}, 0.0);
  s.vehicles.front().q_WB = Eigen::Quaterniond::Identity();
  s.body.vehicles.front().R_WB.setIdentity();
  s.aero.vehicles.front().wind_W.setZero();
  s.body.vehicles.front().p_attachment_W = {0.0, 0.0, 0.55};
  s.body.p_mass_W = {0.9, 0.0, 0.52};
  const Camera cam = Camera::perspective({0.45, -2.2, 1.9}, {0.45, 0.0, 0.5},
                                         Eigen::Vector3d::UnitZ(), 60.0, kW, kH);
  // The same geometry; only the contact radii decide whether the bodies touch (0.05 and 0.02:
  // within 1 mm; 0.01 and 0.005: 4 cm and 1.5 cm clear).
  scene.vehicle_contact_radius_m = 0.05;
  scene.load_contact_radius_m = 0.02;
  const Image touching = renderOnce(scene, s, cam);
  scene.vehicle_contact_radius_m = 0.01;
  scene.load_contact_radius_m = 0.005;
  const Image clear = renderOnce(scene, s, cam);
  scene.vehicle_contact_radius_m = 0.05;  // the vehicle only
  const Image vehicle_only = renderOnce(scene, s, cam);

  const double vehicle_ring_m = 1.6 * scene.arm_length_m, load_ring_m = 0.12;
  const auto vehicle_ring = projectedCircle(cam, {0.0, 0.0, 0.5}, vehicle_ring_m);
  const auto load_ring = projectedCircle(cam, {0.9, 0.0, 0.5}, load_ring_m);
  const auto both = differing(touching, clear);
  EXPECT_GT(both.size(), 300u);
  int white = 0, at_load = 0;
  for (const Eigen::Vector2d& p : both) {
    at_load += polylineDistance_px(p, load_ring) < 6.0;
    const double d =
        std::min(polylineDistance_px(p, vehicle_ring), polylineDistance_px(p, load_ring));
    EXPECT_LT(d, 6.0) << "a changed pixel off the rings at " << p.transpose();
    const auto* c = touching.pixel(static_cast<int>(p.x()), static_cast<int>(p.y()));
    white += c[0] > 235 && c[1] > 235 && c[2] > 235;
  }
  EXPECT_GT(white, 150) << "the rings are white";
  EXPECT_GT(at_load, 40) << "no ring around the load";
  int load_changed = 0;
  for (const Eigen::Vector2d& p : differing(vehicle_only, clear)) {
    EXPECT_LT(polylineDistance_px(p, vehicle_ring), 6.0) << p.transpose();
    load_changed += polylineDistance_px(p, load_ring) < 6.0;
  }
  EXPECT_EQ(load_changed, 0) << "the load's ring drawn while it is clear of the ground";
  // Without a ground nothing is marked, whatever the radii.
  scene.ground_enabled = false;
  const Image no_ground = renderOnce(scene, s, cam);
  scene.vehicle_contact_radius_m = 0.01;
  EXPECT_TRUE(differing(no_ground, renderOnce(scene, s, cam)).empty());
}

}  // namespace
}  // namespace slungsim
