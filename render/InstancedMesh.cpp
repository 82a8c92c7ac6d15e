#include "render/InstancedMesh.hpp"

namespace slungsim {

namespace {
constexpr int kFloatsPerInstance = 16 + 4 + 1;
}

InstancedMesh::InstancedMesh(const MeshData& data)
    : vao_(makeVertexArray()),
      vertices_(makeBuffer()),
      instances_(makeBuffer()),
      vertex_count_(data.vertexCount()) {
  glBindVertexArray(vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, vertices_.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.vertices.size() * sizeof(float)),
               data.vertices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<void*>(3 * sizeof(float)));
  glBindBuffer(GL_ARRAY_BUFFER, instances_.get());
  const GLsizei stride = kFloatsPerInstance * sizeof(float);
  for (int c = 0; c < 4; ++c) {  // mat4 model = 4 vec4 columns at locations 2..5
    glEnableVertexAttribArray(2 + c);
    glVertexAttribPointer(2 + c, 4, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<void*>(static_cast<std::size_t>(4 * c) * sizeof(float)));
    glVertexAttribDivisor(2 + c, 1);
  }
  glEnableVertexAttribArray(6);
  glVertexAttribPointer(6, 4, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(16 * sizeof(float)));
  glVertexAttribDivisor(6, 1);
  glEnableVertexAttribArray(7);
  glVertexAttribPointer(7, 1, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(20 * sizeof(float)));
  glVertexAttribDivisor(7, 1);
  glBindVertexArray(0);
}

long InstancedMesh::draw(const std::vector<MeshInstance>& instances) {
  if (instances.empty()) return 0;
  staging_.clear();
  for (const auto& inst : instances) {
    staging_.insert(staging_.end(), inst.model_W.data(), inst.model_W.data() + 16);
    staging_.insert(staging_.end(), inst.rgba.data(), inst.rgba.data() + 4);
    staging_.push_back(inst.unlit);
  }
  glBindVertexArray(vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, instances_.get());
  const std::size_t bytes = staging_.size() * sizeof(float);
  if (bytes > capacity_) {
    capacity_ = bytes * 2;
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity_), nullptr, GL_STREAM_DRAW);
  }
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), staging_.data());
  glDrawArraysInstanced(GL_TRIANGLES, 0, vertex_count_, static_cast<GLsizei>(instances.size()));
  glBindVertexArray(0);
  return static_cast<long>(triangleCount()) * static_cast<long>(instances.size());
}

}  // namespace slungsim
