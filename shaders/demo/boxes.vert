// Wireframe boxes of the octree's nodes of one level: 24 vertices (12 edges) per node of the
// tile range drawn, the node's cell from its position (the build's node positions); nodes
// without content collapse outside the clip volume.
#include "shared/bindings.h"
#include "shared/octree.h"
#include "shared/voxel_fragment.h"

layout(std430, binding = SVO_BIND_NODE_POOL) readonly restrict buffer NodePool {
  OctreeNode nodes[];
};
layout(std430, binding = SVO_BIND_NODE_POSITIONS) readonly restrict buffer NodePositions {
  uint positions[];
};

uniform mat4 viewProjection;
uniform vec3 gridOrigin;
uniform float gridExtent;
uniform uint level;
uniform uint firstNode;

out vec3 boxColour;

const uint kEdges[24] = uint[24](0u, 1u, 2u, 3u, 4u, 5u, 6u, 7u,   // along x
                                 0u, 2u, 1u, 3u, 4u, 6u, 5u, 7u,   // along y
                                 0u, 4u, 1u, 5u, 2u, 6u, 3u, 7u);  // along z

void main() {
  uint node = firstNode + uint(gl_VertexID) / 24u;
  uint word = nodes[node].child;
  if ((word & (SVO_NODE_SUBDIVIDE | SVO_NODE_LEAF)) == 0u) {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    boxColour = vec3(0.0);
    return;
  }
  uint corner = kEdges[uint(gl_VertexID) % 24u];
  vec3 c = vec3(float(corner & 1u), float((corner >> 1u) & 1u), float((corner >> 2u) & 1u));
  vec3 p = vec3(svoUnpackPosition(positions[node]));
  float size = gridExtent / float(1u << level);
  gl_Position = viewProjection * vec4(gridOrigin + (p + c) * size, 1.0);
  boxColour = (word & SVO_NODE_LEAF) != 0u ? vec3(1.0, 0.85, 0.2) : vec3(0.3, 0.9, 1.0);
}
