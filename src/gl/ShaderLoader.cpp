#include "gl/ShaderLoader.h"

#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace svo::gl {
namespace fs = std::filesystem;

namespace {

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

struct Resolver {
  const fs::path& root;
  ResolvedSource out;
  std::set<fs::path> included;  // include-once, like #pragma once
  std::vector<fs::path> stack;

  int fileIndex(const fs::path& p) {
    for (size_t i = 0; i < out.files.size(); ++i) {
      if (out.files[i] == p) return int(i);
    }
    out.files.push_back(p);
    return int(out.files.size() - 1);
  }

  void append(const fs::path& path, const std::string& includer, int includerLine) {
    fs::path canonical = fs::weakly_canonical(path);
    for (const auto& s : stack) {
      if (s == canonical) {
        throw ShaderError(includer + ":" + std::to_string(includerLine) +
                          ": include cycle through " + path.string());
      }
    }
    if (included.count(canonical)) return;
    std::string text = readFile(canonical);
    if (text.empty() && !fs::exists(canonical)) {
      if (includer.empty()) throw ShaderError(path.string() + ": shader file not found");
      throw ShaderError(includer + ":" + std::to_string(includerLine) + ": included file '" +
                        path.string() + "' not found");
    }
    included.insert(canonical);
    stack.push_back(canonical);
    const int index = fileIndex(canonical);
    const std::string name = fs::relative(canonical, root).generic_string();
    static const std::regex includeRe(R"(^\s*#\s*include\s*"([^"]+)\"\s*$)");
    static const std::regex versionRe(R"(^\s*#\s*version\b.*)");
    out.text += "#line 1 " + std::to_string(index) + "\n";
    int lineNo = 0;
    for (const std::string& line : splitLines(text)) {
      ++lineNo;
      std::smatch m;
      if (std::regex_match(line, m, includeRe)) {
        fs::path rel = m[1].str();
        fs::path candidate = canonical.parent_path() / rel;
        if (!fs::exists(candidate)) candidate = root / rel;
        append(candidate, name, lineNo);
        out.text += "#line " + std::to_string(lineNo + 1) + " " + std::to_string(index) + "\n";
      } else if (std::regex_match(line, versionRe)) {
        throw ShaderError(name + ":" + std::to_string(lineNo) +
                          ": remove #version; the loader prepends #version 450");
      } else {
        out.text += line;
        out.text += '\n';
      }
    }
    stack.pop_back();
  }
};

}  // namespace

GLenum stageFromExtension(const fs::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".vert") return GL_VERTEX_SHADER;
  if (ext == ".geom") return GL_GEOMETRY_SHADER;
  if (ext == ".frag") return GL_FRAGMENT_SHADER;
  if (ext == ".comp") return GL_COMPUTE_SHADER;
  if (ext == ".tesc") return GL_TESS_CONTROL_SHADER;
  if (ext == ".tese") return GL_TESS_EVALUATION_SHADER;
  throw ShaderError(file.string() + ": unknown shader stage, expected .vert .geom .frag or .comp");
}

ShaderLibrary::ShaderLibrary(fs::path root) : root_(std::move(root)) {
  if (root_.empty()) {
    const char* env = std::getenv("SVO_SHADER_DIR");
    root_ = env != nullptr && *env != '\0' ? fs::path(env) : fs::path(SVO_SHADER_DIR);
  }
  if (!fs::is_directory(root_)) {
    throw ShaderError(root_.string() + ": shader directory not found (set SVO_SHADER_DIR)");
  }
  root_ = fs::weakly_canonical(root_);
}

ResolvedSource ShaderLibrary::resolve(const std::string& file,
                                      const std::vector<ShaderDefine>& defines) const {
  Resolver r{root_, {}, {}, {}};
  r.out.text = "#version 450 core\n";
  for (const auto& d : defines) r.out.text += "#define " + d.name + " " + d.value + "\n";
  r.append(root_ / file, "", 0);
  return r.out;
}

std::string ShaderLibrary::explainLog(const std::string& log, const ResolvedSource& source) {
  // Mesa: "0:12(3): error: ...", NVIDIA: "0(12) : error ...".
  static const std::regex mesaRe(R"(^(\d+):(\d+)\((\d+)\):\s*(.*)$)");
  static const std::regex nvRe(R"(^(\d+)\((\d+)\)\s*:\s*(.*)$)");
  std::map<size_t, std::vector<std::string>> fileLines;
  std::string out;
  for (const std::string& line : splitLines(log)) {
    std::smatch m;
    size_t fileIdx = 0;
    int lineNo = 0;
    std::string rest;
    if (std::regex_match(line, m, mesaRe)) {
      fileIdx = std::stoul(m[1].str());
      lineNo = std::stoi(m[2].str());
      rest = m[4].str();
    } else if (std::regex_match(line, m, nvRe)) {
      fileIdx = std::stoul(m[1].str());
      lineNo = std::stoi(m[2].str());
      rest = m[3].str();
    } else {
      if (!line.empty()) out += line + "\n";
      continue;
    }
    if (fileIdx >= source.files.size()) {
      out += line + "\n";
      continue;
    }
    const fs::path& file = source.files[fileIdx];
    out += file.filename().string() + ":" + std::to_string(lineNo) + ": " + rest + "\n";
    auto it = fileLines.find(fileIdx);
    if (it == fileLines.end()) it = fileLines.emplace(fileIdx, splitLines(readFile(file))).first;
    if (lineNo >= 1 && size_t(lineNo) <= it->second.size()) {
      out += "    " + std::to_string(lineNo) + " | " + it->second[size_t(lineNo) - 1] + "\n";
    }
  }
  return out;
}

Program ShaderLibrary::build(const std::string& label, const std::vector<std::string>& stages,
                             const std::vector<ShaderDefine>& defines) const {
  Program program(label);
  std::vector<Shader> shaders;
  for (const std::string& file : stages) {
    const GLenum stage = stageFromExtension(file);
    ResolvedSource src = resolve(file, defines);
    Shader shader(label + ":" + file, stage);
    const char* text = src.text.c_str();
    glShaderSource(shader.id(), 1, &text, nullptr);
    glCompileShader(shader.id());
    GLint ok = 0;
    glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
      GLint length = 0;
      glGetShaderiv(shader.id(), GL_INFO_LOG_LENGTH, &length);
      std::string log(size_t(std::max(length, 1)), '\0');
      glGetShaderInfoLog(shader.id(), GLsizei(log.size()), nullptr, log.data());
      throw ShaderError("compiling " + file + " for program '" + label + "' failed:\n" +
                        explainLog(log, src));
    }
    glAttachShader(program.id(), shader.id());
    shaders.push_back(std::move(shader));
  }
  glLinkProgram(program.id());
  GLint ok = 0;
  glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
  for (const Shader& s : shaders) glDetachShader(program.id(), s.id());
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetProgramiv(program.id(), GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(std::max(length, 1)), '\0');
    glGetProgramInfoLog(program.id(), GLsizei(log.size()), nullptr, log.data());
    throw ShaderError("linking program '" + label + "' failed:\n" + log);
  }
  return program;
}

}  // namespace svo::gl
