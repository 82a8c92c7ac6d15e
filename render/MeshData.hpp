#pragma once
// Low-poly unit primitives (interleaved position + normal, non-indexed triangles). Every shape
// spans a unit size so the instance transform's scale is the full size of the part:
//   box       [-0.5, 0.5]^3
//   cylinder  diameter 1 about z, z in [-0.5, 0.5], with caps
//   sphere    diameter 1
//   cone      base diameter 1 at z = 0, apex at z = 1

#include <vector>

namespace slungsim {

struct MeshData {
  std::vector<float> vertices;  ///< x y z nx ny nz per vertex
  int vertexCount() const { return static_cast<int>(vertices.size() / 6); }
  int triangleCount() const { return vertexCount() / 3; }

  static MeshData box();
  static MeshData cylinder(int segments);
  static MeshData sphere(int slices, int stacks);
  static MeshData cone(int segments);
};

}  // namespace slungsim
