#pragma once
// A linked GLSL program (vertex + fragment) with cached uniform locations. Compile and link errors
// throw std::runtime_error with the driver's log and the program's name.

#include <Eigen/Core>
#include <string>
#include <unordered_map>

#include "render/GlHandle.hpp"

namespace slungsim {

class ShaderProgram {
 public:
  ShaderProgram(std::string name, const char* vertex_src, const char* fragment_src);
  /// `src` with `#define NAME 1` after its first line (GLSL wants #version first): a variant.
  static std::string withDefine(const char* src, const char* name);
  void use() const { glUseProgram(program_.get()); }
  GLint uniform(const char* uniform_name);
  void set(const char* n, float v) { glUniform1f(uniform(n), v); }
  void set(const char* n, int v) { glUniform1i(uniform(n), v); }
  void set(const char* n, const Eigen::Vector2f& v) { glUniform2fv(uniform(n), 1, v.data()); }
  void set(const char* n, const Eigen::Vector3f& v) { glUniform3fv(uniform(n), 1, v.data()); }
  void set(const char* n, const Eigen::Vector4f& v) { glUniform4fv(uniform(n), 1, v.data()); }
  void set(const char* n, const Eigen::Matrix4f& m) {
    glUniformMatrix4fv(uniform(n), 1, GL_FALSE, m.data());
  }

 private:
  std::string name_;
  GlProgramHandle program_;
  std::unordered_map<std::string, GLint> locations_;
};

}  // namespace slungsim
