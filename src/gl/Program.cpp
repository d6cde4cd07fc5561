#include "gl/Program.h"

#include "core/Error.h"
#include "gl/Debug.h"
#include "gl/ShaderSource.h"

namespace ptvr {

std::string describeVariant(const std::vector<std::string>& defines) {
  if (defines.empty()) return "[no defines]";
  std::string s = "[";
  for (std::size_t i = 0; i < defines.size(); ++i) s += (i ? ", " : "") + defines[i];
  return s + "]";
}

namespace {

std::string shaderLog(GLuint shader) {
  GLint n = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &n);
  std::string log(std::size_t(n > 0 ? n : 0), '\0');
  if (n > 0) glGetShaderInfoLog(shader, n, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

std::string programLog(GLuint program) {
  GLint n = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &n);
  std::string log(std::size_t(n > 0 ? n : 0), '\0');
  if (n > 0) glGetProgramInfoLog(program, n, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

GLShader compile(GLenum type, const std::string& file, const std::vector<std::string>& defines,
                 const ShaderFileReader& reader) {
  ShaderText src = reader ? preprocessShader(file, defines, reader) : preprocessShader(file, defines);
  GLShader shader = GLShader::create(type);
  const char* text = src.text.c_str();
  const GLint length = GLint(src.text.size());
  glShaderSource(shader.id(), 1, &text, &length);
  glCompileShader(shader.id());
  GLint ok = GL_FALSE;
  glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
  if (!ok) {
    std::string legend;
    if (src.sources.size() > 1) {
      legend = " (sources:";
      for (std::size_t i = 0; i < src.sources.size(); ++i)
        legend += (i ? ", " : " ") + std::to_string(i) + " = " + src.sources[i];
      legend += ")";
    }
    throw Error("Program::build: compiling " + file + " " + describeVariant(defines) +
                " failed" + legend + ":\n" + shaderLog(shader.id()));
  }
  labelObject(GL_SHADER, shader.id(), file);
  return shader;
}

}  // namespace

Program Program::build(const ProgramDesc& desc) {
  const std::pair<GLenum, const std::string*> stages[] = {
      {GL_VERTEX_SHADER, &desc.vertex},
      {GL_GEOMETRY_SHADER, &desc.geometry},
      {GL_FRAGMENT_SHADER, &desc.fragment},
      {GL_COMPUTE_SHADER, &desc.compute}};
  std::string files;
  for (const auto& [type, file] : stages)
    if (!file->empty()) files += (files.empty() ? "" : " + ") + *file;
  if (files.empty()) throw Error("Program::build: no shader stage given");
  if (!desc.compute.empty() && files != desc.compute)
    throw Error("Program::build: " + files + ": a compute shader cannot share a program");

  Program p;
  p.desc_ = desc;
  p.name_ = files + " " + describeVariant(desc.defines);
  std::vector<GLShader> shaders;
  for (const auto& [type, file] : stages)
    if (!file->empty()) shaders.push_back(compile(type, *file, desc.defines, desc.reader));

  p.program_ = GLProgram::create();
  for (const auto& s : shaders) glAttachShader(p.program_.id(), s.id());
  glLinkProgram(p.program_.id());
  for (const auto& s : shaders) glDetachShader(p.program_.id(), s.id());
  GLint ok = GL_FALSE;
  glGetProgramiv(p.program_.id(), GL_LINK_STATUS, &ok);
  if (!ok)
    throw Error("Program::build: linking " + p.name_ + " failed:\n" + programLog(p.program_.id()));
  labelObject(GL_PROGRAM, p.program_.id(), desc.label.empty() ? p.name_ : desc.label);
  return p;
}

std::string Program::reload() {
  try {
    *this = build(desc_);
    return {};
  } catch (const Error& e) {
    return e.what();
  }
}

GLint Program::uniform(const std::string& name) const {
  auto it = uniforms_.find(name);
  if (it != uniforms_.end()) return it->second;
  GLint loc = glGetUniformLocation(program_.id(), name.c_str());
  uniforms_.emplace(name, loc);
  return loc;
}

GLint Program::requireUniform(const std::string& name) const {
  GLint loc = uniform(name);
  if (loc < 0) throw Error("Program::requireUniform: " + name_ + " has no active uniform '" + name + "'");
  return loc;
}

}  // namespace ptvr
