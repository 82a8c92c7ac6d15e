#include "render/MeshData.hpp"

#include <Eigen/Core>
#include <cmath>
#include <numbers>

namespace slungsim {

namespace {
using V3 = Eigen::Vector3f;
void push(MeshData& m, const V3& p, const V3& n) {
  m.vertices.insert(m.vertices.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
}
void tri(MeshData& m, const V3& a, const V3& b, const V3& c, const V3& n) {
  push(m, a, n);
  push(m, b, n);
  push(m, c, n);
}
constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;
}  // namespace

MeshData MeshData::box() {
  MeshData m;
  for (int axis = 0; axis < 3; ++axis) {
    for (float sign : {-1.0f, 1.0f}) {
      V3 n = V3::Zero();
      n[axis] = sign;
      V3 u = V3::Zero(), v = V3::Zero();
      u[(axis + 1) % 3] = 0.5f;
      v[(axis + 2) % 3] = 0.5f;
      if (sign < 0) std::swap(u, v);
      const V3 c = 0.5f * n;
      tri(m, c - u - v, c + u - v, c + u + v, n);
      tri(m, c - u - v, c + u + v, c - u + v, n);
    }
  }
  return m;
}

MeshData MeshData::cylinder(int segments) {
  MeshData m;
  for (int i = 0; i < segments; ++i) {
    const float a0 = kTwoPi * i / segments, a1 = kTwoPi * (i + 1) / segments;
    const V3 d0(std::cos(a0), std::sin(a0), 0), d1(std::cos(a1), std::sin(a1), 0);
    const V3 b0 = 0.5f * d0 - V3(0, 0, 0.5f), b1 = 0.5f * d1 - V3(0, 0, 0.5f);
    const V3 t0 = b0 + V3(0, 0, 1), t1 = b1 + V3(0, 0, 1);
    push(m, b0, d0);
    push(m, b1, d1);
    push(m, t1, d1);
    push(m, b0, d0);
    push(m, t1, d1);
    push(m, t0, d0);
    tri(m, V3(0, 0, 0.5f), t0, t1, V3(0, 0, 1));
    tri(m, V3(0, 0, -0.5f), b1, b0, V3(0, 0, -1));
  }
  return m;
}

MeshData MeshData::sphere(int slices, int stacks) {
  MeshData m;
  auto at = [&](int i, int j) {
    const float th = std::numbers::pi_v<float> * j / stacks;  // from +z
    const float ph = kTwoPi * i / slices;
    return V3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
  };
  for (int j = 0; j < stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      const V3 a = at(i, j), b = at(i, j + 1), c = at(i + 1, j + 1), d = at(i + 1, j);
      if (j != stacks - 1) {
        push(m, 0.5f * a, a);
        push(m, 0.5f * b, b);
        push(m, 0.5f * c, c);
      }
      if (j != 0) {
        push(m, 0.5f * a, a);
        push(m, 0.5f * c, c);
        push(m, 0.5f * d, d);
      }
    }
  }
  return m;
}

MeshData MeshData::cone(int segments) {
  MeshData m;
  const float slope = 0.5f;  // radius 0.5 over height 1
  for (int i = 0; i < segments; ++i) {
    const float a0 = kTwoPi * i / segments, a1 = kTwoPi * (i + 1) / segments;
    const V3 d0(std::cos(a0), std::sin(a0), 0), d1(std::cos(a1), std::sin(a1), 0);
    const V3 n0 = (d0 + V3(0, 0, slope)).normalized(), n1 = (d1 + V3(0, 0, slope)).normalized();
    const float am = 0.5f * (a0 + a1);
    const V3 nm = (V3(std::cos(am), std::sin(am), 0) + V3(0, 0, slope)).normalized();
    push(m, 0.5f * d0, n0);
    push(m, 0.5f * d1, n1);
    push(m, V3(0, 0, 1), nm);
    tri(m, V3::Zero(), 0.5f * d1, 0.5f * d0, V3(0, 0, -1));
  }
  return m;
}

}  // namespace slungsim
