#include "dense/DenseReadback.h"

#include "shared/dense.h"

namespace svo {

DenseLevel readDenseLevel(const gl::Texture& texture, int n, int level) {
  DenseLevel out;
  out.n = n;
  out.texels.resize(std::size_t(n) * std::size_t(n) * std::size_t(n));
  if (out.texels.empty()) return out;
  glGetTextureImage(texture.id(), level, GL_RGBA, GL_FLOAT,
                    GLsizei(out.texels.size() * sizeof(glm::vec4)), out.texels.data());
  return out;
}

std::vector<std::uint32_t> readDenseIntegers(const gl::Texture& texture, int n, int level) {
  std::vector<std::uint32_t> out(std::size_t(n) * std::size_t(n) * std::size_t(n));
  if (out.empty()) return out;
  glGetTextureImage(texture.id(), level, GL_RED_INTEGER, GL_UNSIGNED_INT,
                    GLsizei(out.size() * sizeof(std::uint32_t)), out.data());
  return out;
}

std::vector<std::uint32_t> readDenseVoxels(const DenseStore& store) {
  return store.voxels.read<std::uint32_t>(store.voxelCount, 4);
}

DenseLevel preIntegrate(const DenseLevel& children, int d) {
  DenseLevel out;
  out.n = children.n / 2;
  out.texels.resize(std::size_t(out.n) * std::size_t(out.n) * std::size_t(out.n));
  const int axis = d / 2, u = (axis + 1) % 3, v = (axis + 2) % 3;
  const bool negative = (d & 1) != 0;
  for (int z = 0; z < out.n; ++z) {
    for (int y = 0; y < out.n; ++y) {
      for (int x = 0; x < out.n; ++x) {
        glm::vec4 sum(0.0f);
        for (int r = 0; r < 4; ++r) {
          glm::ivec3 lo(2 * x, 2 * y, 2 * z);
          lo[u] += r & 1;
          lo[v] += r >> 1;
          glm::ivec3 hi = lo;
          hi[axis] += 1;
          const glm::vec4 c0 = children.at(lo.x, lo.y, lo.z), c1 = children.at(hi.x, hi.y, hi.z);
          const glm::vec4 front = negative ? c1 : c0, back = negative ? c0 : c1;
          sum += glm::vec4(glm::vec3(front) + (1.0f - front.w) * glm::vec3(back),
                           front.w + (1.0f - front.w) * back.w);
        }
        out.at(x, y, z) = 0.25f * sum;
      }
    }
  }
  return out;
}

std::vector<std::vector<std::uint32_t>> occupancyPyramid(const std::vector<std::uint32_t>& level0,
                                                         int depth) {
  std::vector<std::vector<std::uint32_t>> levels(std::size_t(depth) + 1);
  for (int l = 0; l <= depth; ++l) {
    const int n = (1 << depth) >> l;
    std::vector<std::uint32_t>& occ = levels[std::size_t(l)];
    occ.assign(std::size_t(n) * std::size_t(n) * std::size_t(n), 0u);
    const auto idx = [](int m, int x, int y, int z) {
      return (std::size_t(z) * std::size_t(m) + std::size_t(y)) * std::size_t(m) + std::size_t(x);
    };
    for (int z = 0; z < n; ++z) {
      for (int y = 0; y < n; ++y) {
        for (int x = 0; x < n; ++x) {
          std::uint32_t bit = 0;
          if (l == 0) {
            bit = level0[idx(n, x, y, z)] != 0u ? 1u : 0u;
          } else {
            const std::vector<std::uint32_t>& below = levels[std::size_t(l) - 1];
            for (int c = 0; c < 8; ++c) {
              bit |= below[idx(2 * n, 2 * x + (c & 1), 2 * y + ((c >> 1) & 1), 2 * z + (c >> 2))] &
                     SVO_DENSE_OCCUPIED;
            }
          }
          occ[idx(n, x, y, z)] = bit;
        }
      }
    }
    std::vector<std::uint32_t> withNear = occ;
    for (int z = 0; z < n; ++z) {
      for (int y = 0; y < n; ++y) {
        for (int x = 0; x < n; ++x) {
          bool near = false;
          for (int k = 0; k < 27 && !near; ++k) {
            const int qx = x + k % 3 - 1, qy = y + (k / 3) % 3 - 1, qz = z + k / 9 - 1;
            if (qx < 0 || qy < 0 || qz < 0 || qx >= n || qy >= n || qz >= n) continue;
            near = (occ[idx(n, qx, qy, qz)] & SVO_DENSE_OCCUPIED) != 0u;
          }
          if (near) withNear[idx(n, x, y, z)] |= SVO_DENSE_NEAR;
        }
      }
    }
    occ = std::move(withNear);
  }
  return levels;
}

}  // namespace svo
