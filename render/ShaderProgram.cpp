#include "render/ShaderProgram.hpp"

#include <stdexcept>
#include <vector>

namespace slungsim {

namespace {
GlShaderHandle compile(const std::string& name, GLenum type, const char* src) {
  GlShaderHandle shader(glCreateShader(type));
  glShaderSource(shader.get(), 1, &src, nullptr);
  glCompileShader(shader.get());
  GLint ok = 0;
  glGetShaderiv(shader.get(), GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetShaderiv(shader.get(), GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(static_cast<std::size_t>(len > 0 ? len : 1), '\0');
    glGetShaderInfoLog(shader.get(), len, nullptr, log.data());
    throw std::runtime_error("ShaderProgram '" + name +
                             "': " + (type == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                             " shader failed to compile:\n" + log.data());
  }
  return shader;
}
}  // namespace

ShaderProgram::ShaderProgram(std::string name, const char* vertex_src, const char* fragment_src)
    : name_(std::move(name)) {
  GlShaderHandle vs = compile(name_, GL_VERTEX_SHADER, vertex_src);
  GlShaderHandle fs = compile(name_, GL_FRAGMENT_SHADER, fragment_src);
  program_ = GlProgramHandle(glCreateProgram());
  glAttachShader(program_.get(), vs.get());
  glAttachShader(program_.get(), fs.get());
  glLinkProgram(program_.get());
  GLint ok = 0;
  glGetProgramiv(program_.get(), GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetProgramiv(program_.get(), GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(static_cast<std::size_t>(len > 0 ? len : 1), '\0');
    glGetProgramInfoLog(program_.get(), len, nullptr, log.data());
    throw std::runtime_error("ShaderProgram '" + name_ + "': link failed:\n" + log.data());
  }
  glDetachShader(program_.get(), vs.get());
  glDetachShader(program_.get(), fs.get());
}

std::string ShaderProgram::withDefine(const char* src, const char* name) {
  const std::string s(src);
  const std::size_t eol = s.find('\n') + 1;  // 0 (the very start) without a newline
  return s.substr(0, eol) + "#define " + name + " 1\n" + s.substr(eol);
}

GLint ShaderProgram::uniform(const char* uniform_name) {
  auto it = locations_.find(uniform_name);
  if (it != locations_.end()) return it->second;
  const GLint loc = glGetUniformLocation(program_.get(), uniform_name);
  locations_.emplace(uniform_name, loc);
  return loc;
}

}  // namespace slungsim
