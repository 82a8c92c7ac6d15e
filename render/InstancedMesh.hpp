#pragma once
// One primitive on the GPU drawn many times per frame with per-instance transform and colour
// (glDrawArraysInstanced): the four rotors, eight blades, arms and arrow parts cost one draw
// call per primitive.

#include <Eigen/Core>
#include <vector>

#include "render/GlHandle.hpp"
#include "render/MeshData.hpp"

namespace slungsim {

struct MeshInstance {
  Eigen::Matrix4f model_W = Eigen::Matrix4f::Identity();  ///< part -> world
  Eigen::Vector4f rgba = Eigen::Vector4f::Ones();
  float unlit = 0.0f;  ///< 1 = flat colour, no lighting (used by tests' marker colours)
};

class InstancedMesh {
 public:
  explicit InstancedMesh(const MeshData& data);
  /// Draws all instances with the currently bound program; returns the triangles submitted.
  long draw(const std::vector<MeshInstance>& instances);
  int triangleCount() const { return vertex_count_ / 3; }

 private:
  GlVertexArray vao_;
  GlBuffer vertices_, instances_;
  int vertex_count_ = 0;
  std::vector<float> staging_;
  std::size_t capacity_ = 0;
};

}  // namespace slungsim
