// Move-only RAII owners of GL objects, created with DSA (glCreate*) and named with
// glObjectLabel for debuggers. A default-constructed or moved-from handle owns nothing
// and deletes nothing.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glad/gl.h>

namespace svo::gl {

class Handle {
 public:
  Handle() = default;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
  [[nodiscard]] GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }

 protected:
  ~Handle() = default;
  GLuint id_ = 0;
};

#define SVO_GL_MOVE_ASSIGN(Type)                           \
  Type& operator=(Type&& other) noexcept {                 \
    if (this != &other) {                                  \
      reset();                                             \
      id_ = std::exchange(other.id_, 0);                   \
      moveExtra(other);                                    \
    }                                                      \
    return *this;                                          \
  }                                                        \
  Type(Type&& other) noexcept : Handle(std::move(other)) { \
    moveExtra(other);                                      \
  }                                                        \
  ~Type() {                                                \
    reset();                                               \
  }

class Buffer : public Handle {
 public:
  Buffer() = default;
  // Immutable storage of `bytes` (at least 4), dynamic and readable.
  Buffer(std::string_view label, std::size_t bytes, const void* data = nullptr);
  SVO_GL_MOVE_ASSIGN(Buffer)

  [[nodiscard]] std::size_t size() const { return size_; }
  void upload(const void* data, std::size_t bytes, std::size_t offset = 0);
  void download(void* data, std::size_t bytes, std::size_t offset = 0) const;
  void clearToZero();
  template <class T>
  std::vector<T> read(std::size_t count, std::size_t offset = 0) const {
    std::vector<T> out(count);
    if (count > 0) download(out.data(), count * sizeof(T), offset);
    return out;
  }
  void reset();

 private:
  void moveExtra(Buffer& other) { size_ = std::exchange(other.size_, 0); }
  std::size_t size_ = 0;
};

class Texture : public Handle {
 public:
  Texture() = default;
  Texture(std::string_view label, GLenum target);
  SVO_GL_MOVE_ASSIGN(Texture)

  [[nodiscard]] GLenum target() const { return target_; }
  void reset();

 private:
  void moveExtra(Texture& other) { target_ = std::exchange(other.target_, GLenum(0)); }
  GLenum target_ = 0;
};

class Shader : public Handle {
 public:
  Shader() = default;
  Shader(std::string_view label, GLenum stage);
  SVO_GL_MOVE_ASSIGN(Shader)
  void reset();

 private:
  void moveExtra(Shader&) {}
};

class Program : public Handle {
 public:
  Program() = default;
  explicit Program(std::string_view label);
  SVO_GL_MOVE_ASSIGN(Program)

  void use() const { glUseProgram(id_); }
  // The location of uniform `name` (-1 if the program has none), asked of GL once per name;
  // a program is linked once, so its locations do not change.
  [[nodiscard]] GLint uniform(const char* name) const;
  [[nodiscard]] const std::string& label() const { return label_; }
  void reset();

 private:
  void moveExtra(Program& other) {
    label_ = std::move(other.label_);
    uniforms_ = std::exchange(other.uniforms_, {});
  }
  std::string label_;
  mutable std::vector<std::pair<std::string, GLint>> uniforms_;  // the locations asked for
};

class Framebuffer : public Handle {
 public:
  Framebuffer() = default;
  explicit Framebuffer(std::string_view label);
  SVO_GL_MOVE_ASSIGN(Framebuffer)
  void reset();

 private:
  void moveExtra(Framebuffer&) {}
};

class VertexArray : public Handle {
 public:
  VertexArray() = default;
  explicit VertexArray(std::string_view label);
  SVO_GL_MOVE_ASSIGN(VertexArray)
  void reset();

 private:
  void moveExtra(VertexArray&) {}
};

class Query : public Handle {
 public:
  Query() = default;
  Query(std::string_view label, GLenum target);
  SVO_GL_MOVE_ASSIGN(Query)
  [[nodiscard]] GLenum target() const { return target_; }
  void reset();

 private:
  void moveExtra(Query& other) { target_ = std::exchange(other.target_, GLenum(0)); }
  GLenum target_ = 0;
};

class Sampler : public Handle {
 public:
  Sampler() = default;
  explicit Sampler(std::string_view label);
  SVO_GL_MOVE_ASSIGN(Sampler)
  void reset();

 private:
  void moveExtra(Sampler&) {}
};

#undef SVO_GL_MOVE_ASSIGN

}  // namespace svo::gl
