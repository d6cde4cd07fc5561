#pragma once
// A linked GL program built from shader files under shaders/ (embedded, or read from
// $PTVR_SHADER_DIR for live reload), one variant per list of #defines:
//   Program p = Program::build({.vertex = "test_fill.vert", .fragment = "test_fill.frag",
//                               .defines = {"PTVR_FLAT 1"}});
//   p.use(); glUniform4f(p.uniform("uColor"), ...);
// Compile and link errors throw Error naming the file(s), the variant's defines and the
// driver's info log.
#include <string>
#include <unordered_map>
#include <vector>

#include "gl/Handles.h"
#include "gl/ShaderSource.h"

namespace ptvr {

struct ProgramDesc {
  // File names under shaders/; empty = no such stage. (Default member initialisers keep
  // designated initialisers such as {.compute = "x.comp"} free of -Wextra warnings.)
  std::string vertex{}, geometry{}, fragment{}, compute{};
  std::vector<std::string> defines{};  // "NAME", "NAME VALUE" or "#define ..."
  std::string label{};                 // debug label; default: the file names
  // Where the files (and their #includes) come from; empty: defaultShaderFileReader().
  // Tests serve a shader written in the test source this way.
  ShaderFileReader reader{};
};

class Program {
public:
  Program() = default;
  static Program build(const ProgramDesc& desc);

  // Live reload (with PTVR_SHADER_DIR): rebuilds from the same description. On success
  // replaces this program and returns ""; on failure keeps it and returns the error.
  std::string reload();

  GLuint id() const { return program_.id(); }
  void use() const { glUseProgram(program_.id()); }
  // Location of a uniform, or -1 when absent (e.g. optimised out): setting -1 is a no-op.
  GLint uniform(const std::string& name) const;
  // As uniform(), but throws Error naming the program when the uniform does not exist.
  GLint requireUniform(const std::string& name) const;
  // "test_fill.vert + test_fill.frag [PTVR_FLAT 1]": what error messages call it.
  const std::string& name() const { return name_; }

private:
  ProgramDesc desc_;
  GLProgram program_;
  std::string name_;
  mutable std::unordered_map<std::string, GLint> uniforms_;
};

// "[A 1, B]" or "[no defines]": how messages name a variant.
std::string describeVariant(const std::vector<std::string>& defines);

}  // namespace ptvr
