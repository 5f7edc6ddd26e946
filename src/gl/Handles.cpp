#include "gl/Handles.h"

#include "gl/Checks.h"

#include <algorithm>

namespace svo::gl {
namespace {
void setLabel(GLenum type, GLuint id, std::string_view text) {
  if (!text.empty() && checksEnabled()) glObjectLabel(type, id, GLsizei(text.size()), text.data());
}
}  // namespace

Buffer::Buffer(std::string_view name, std::size_t bytes, const void* data)
    : size_(std::max<std::size_t>(bytes, 4)) {
  glCreateBuffers(1, &id_);
  setLabel(GL_BUFFER, id_, name);
  glNamedBufferStorage(id_, GLsizeiptr(size_), bytes >= size_ ? data : nullptr,
                       GL_DYNAMIC_STORAGE_BIT | GL_MAP_READ_BIT);
  if (data != nullptr && bytes < size_) upload(data, bytes);
}

void Buffer::upload(const void* data, std::size_t bytes, std::size_t offset) {
  if (bytes > 0) glNamedBufferSubData(id_, GLintptr(offset), GLsizeiptr(bytes), data);
}

void Buffer::download(void* data, std::size_t bytes, std::size_t offset) const {
  if (bytes > 0) glGetNamedBufferSubData(id_, GLintptr(offset), GLsizeiptr(bytes), data);
}

void Buffer::clearToZero() {
  glClearNamedBufferData(id_, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
}

void Buffer::reset() {
  if (id_ != 0) glDeleteBuffers(1, &id_);
  id_ = 0;
  size_ = 0;
}

Texture::Texture(std::string_view name, GLenum target) : target_(target) {
  glCreateTextures(target, 1, &id_);
  setLabel(GL_TEXTURE, id_, name);
}

void Texture::reset() {
  if (id_ != 0) glDeleteTextures(1, &id_);
  id_ = 0;
}

Shader::Shader(std::string_view name, GLenum stage) {
  id_ = glCreateShader(stage);
  setLabel(GL_SHADER, id_, name);
}

void Shader::reset() {
  if (id_ != 0) glDeleteShader(id_);
  id_ = 0;
}

Program::Program(std::string_view name) : label_(name) {
  id_ = glCreateProgram();
  setLabel(GL_PROGRAM, id_, name);
}

GLint Program::uniform(const char* name) const {
  for (const auto& [n, location] : uniforms_) {
    if (n == name) return location;
  }
  const GLint location = glGetUniformLocation(id_, name);
  uniforms_.emplace_back(name, location);
  return location;
}

void Program::reset() {
  if (id_ != 0) glDeleteProgram(id_);
  id_ = 0;
  uniforms_.clear();
}

Framebuffer::Framebuffer(std::string_view name) {
  glCreateFramebuffers(1, &id_);
  setLabel(GL_FRAMEBUFFER, id_, name);
}

void Framebuffer::reset() {
  if (id_ != 0) glDeleteFramebuffers(1, &id_);
  id_ = 0;
}

VertexArray::VertexArray(std::string_view name) {
  glCreateVertexArrays(1, &id_);
  setLabel(GL_VERTEX_ARRAY, id_, name);
}

void VertexArray::reset() {
  if (id_ != 0) glDeleteVertexArrays(1, &id_);
  id_ = 0;
}

Query::Query(std::string_view name, GLenum target) : target_(target) {
  glCreateQueries(target, 1, &id_);
  setLabel(GL_QUERY, id_, name);
}

void Query::reset() {
  if (id_ != 0) glDeleteQueries(1, &id_);
  id_ = 0;
}

Sampler::Sampler(std::string_view name) {
  glCreateSamplers(1, &id_);
  setLabel(GL_SAMPLER, id_, name);
}

void Sampler::reset() {
  if (id_ != 0) glDeleteSamplers(1, &id_);
  id_ = 0;
}

}  // namespace svo::gl
