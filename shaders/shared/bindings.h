// The binding points of the C++/GLSL contract, named once: the shaders' `layout(binding = ...)`
// and the host's glBindBufferBase / glBindImageTexture / glBindTextureUnit take the same names.
// Plain int literals, since a GLSL binding qualifier needs an integer constant expression.
//   SVO_BIND_*  buffer binding points (shader storage, uniform and atomic counter buffers);
//   SVO_TEX_*   texture units (samplers);
//   SVO_IMG_*   image units.
// Each kind is its own namespace in GL, and a number means something only within one program:
// the octree's storage buffers keep one number in every pass, everything else is named per
// pass or per group of passes below. Names used in one program never share a number of one
// kind (tests/test_shader_loader.cpp checks it).
#ifndef SVO_BINDINGS_H
#define SVO_BINDINGS_H

// Storage buffers of the voxel fragments and the octree: one binding each, in every pass.
#define SVO_BIND_FRAGMENTS 0          // FragmentBuffer: the voxel fragment list
#define SVO_BIND_NODE_POOL 1          // NodePool: the octree's node pool
#define SVO_BIND_BUILD_STATE 2        // BuildState: the build's counters and dispatch args
#define SVO_BIND_OCCUPANCY_BITS 3     // OccupancyBits: octree_count's voxel bit set
#define SVO_BIND_LEVEL_COUNTS 4       // LevelCounts: octree_count's nodes per level
#define SVO_BIND_NEIGHBOUR_POOL 5     // NeighbourPool: six neighbour pointers per node
#define SVO_BIND_BRICK_COUNTER 6      // BrickCounter: brick allocation count and overflow
#define SVO_BIND_LEAF_ACCUMULATORS 7  // LeafAccumulators: leaf (or dense voxel) sums
#define SVO_BIND_NODE_POSITIONS 8     // NodePositions: each node's packed position
#define SVO_BIND_FLAGGED_NODES 9      // FlaggedNodes: the build's flagged node list
#define SVO_BIND_TOUCHED_NODES 10     // TouchedNodes: the nodes a dynamic update changed
#define SVO_BIND_STATIC_NODES 11      // StaticNodes: the static octree's saved nodes
#define SVO_BIND_WORK_LIST 12         // WorkList / TargetList: the list a pass reads or fills
#define SVO_BIND_SOURCE_LIST 13       // SourceList: work_list.comp's input list
#define SVO_BIND_MARKS 14             // Marks: work_list.comp's per-node marks
#define SVO_BIND_CHANGED 15           // Changed: dynamic_neighbours.comp's changed flags
#define SVO_BIND_INJECTION 16         // Injection: the radiance injection accumulators
#define SVO_BIND_LEAF_VALUES 17       // LeafValues: each leaf's own values (shared/brick.h)
#define SVO_BIND_VOXEL_MAP 18         // VoxelMap: each brick's voxel slots (shared/brick.h)
#define SVO_BIND_VOXEL_SLOT_COUNTER 19  // SlotCounter: voxel_map.comp's slots handed out

// Buffers of single passes (their numbers overlap the octree's in other programs).
#define SVO_BIND_VOXELIZE_PARAMS 0   // voxelize: uniform block VoxelizeParamsBlock
#define SVO_BIND_FRAGMENT_COUNTER 0  // voxelize: atomic counter of fragments
#define SVO_BIND_SCENE_VERTICES 1    // voxelize: storage buffer of the scene's vertices
#define SVO_BIND_LIGHT_PARAMS 0      // light injection, direct light: uniform LightBlock
#define SVO_BIND_DENSE_VOXELS 1      // dense store: DenseVoxels, the slot of each voxel
#define SVO_BIND_CONE_COUNTERS 2     // cone_trace.comp: samples and skips counters
#define SVO_BIND_PROBES 2            // cone_probe.comp: the probes
#define SVO_BIND_PROBE_RESULTS 3     // cone_probe.comp: their results
#define SVO_BIND_TEST_MARKS 0        // test/dispatch.comp: one mark per thread
#define SVO_BIND_TEST_INPUTS 0       // test/shared_layout.comp: triangle/box cases
#define SVO_BIND_TEST_RESULTS 1      // test/shared_layout.comp: their results
#define SVO_BIND_TEST_COLOURS 2      // test/shared_layout.comp: colours to pack
#define SVO_BIND_TEST_PACKED 3       // test/shared_layout.comp: packed fragments
#define SVO_BIND_TEST_FLOATS 0       // test/packed_float.comp: values to quantize
#define SVO_BIND_TEST_QUANTIZED 1    // test/packed_float.comp: the shader's quantized values

// Texture units. The material's albedo texture (voxelize, G-buffer, shadow map passes).
#define SVO_TEX_MATERIAL_ALBEDO 0
// The G-buffer (cone trace, direct light), the shadow map and the shadow cones' visibility.
#define SVO_TEX_G_POSITION 0
#define SVO_TEX_G_NORMAL 1
#define SVO_TEX_G_ALBEDO 2
#define SVO_TEX_SHADOW_MAP 3
#define SVO_TEX_CONE_VISIBILITY 4
// Voxel attributes, the brick pool's (BrickPool::bindSamplers, four units from ALBEDO) or the
// dense store's: border transfer, mipmap, radiance leaves, light injection resolve, demo.
#define SVO_TEX_VOXEL_ALBEDO 0
#define SVO_TEX_VOXEL_NORMAL 1
#define SVO_TEX_VOXEL_EMISSION 2
#define SVO_TEX_VOXEL_OPACITY 3
// The six radiance directions X+ X- Y+ Y- Z+ Z- (RadiancePool::bindSamplers, dense mipmap)
// and the brick pool's opacity beside them (radiance leaves and mipmap).
#define SVO_TEX_RADIANCE_XP 0
#define SVO_TEX_RADIANCE_XN 1
#define SVO_TEX_RADIANCE_YP 2
#define SVO_TEX_RADIANCE_YN 3
#define SVO_TEX_RADIANCE_ZP 4
#define SVO_TEX_RADIANCE_ZN 5
#define SVO_TEX_RADIANCE_OPACITY 6
// The leaves' radiance colour (RadiancePool::leafColour: radiance per opacity, one per sample).
#define SVO_TEX_RADIANCE_LEAF 7
// What the cones sample (lib/cone_trace.glsl, lib/dense_sample.glsl): the six directions, the
// brick pool's opacity, the dense store's occupancy pyramid.
#define SVO_TEX_CONE_XP 8
#define SVO_TEX_CONE_XN 9
#define SVO_TEX_CONE_YP 10
#define SVO_TEX_CONE_YN 11
#define SVO_TEX_CONE_ZP 12
#define SVO_TEX_CONE_ZN 13
#define SVO_TEX_CONE_OPACITY 14
#define SVO_TEX_CONE_OCCUPANCY 15
// The octree's leaf colour (RadiancePool::leafColour); the dense store's cones bind their
// occupancy pyramid on the same unit instead.
#define SVO_TEX_CONE_LEAF 15
// Composite: the frame's parts.
#define SVO_TEX_COMPOSITE_DIRECT 0
#define SVO_TEX_COMPOSITE_EMISSION 1
#define SVO_TEX_COMPOSITE_ALBEDO 2
#define SVO_TEX_COMPOSITE_DIFFUSE 3
#define SVO_TEX_COMPOSITE_GLOSSY 4
#define SVO_TEX_COMPOSITE_AO 5
#define SVO_TEX_COMPOSITE_POSITION 6  // the G-buffer's, for the edge-aware upsampling
#define SVO_TEX_COMPOSITE_NORMAL 7
// Anti-aliasing (render/fxaa.comp): the composite's display image.
#define SVO_TEX_FXAA_SOURCE 0
// Dense occupancy pyramid (dense_occupancy.comp): the level read.
#define SVO_TEX_OCCUPANCY_PYRAMID 0
// Demo view (demo/view.frag): a 2D image or a 3D texture's slice.
#define SVO_TEX_VIEW_SOURCE 0
#define SVO_TEX_VIEW_VOLUME 1

// Image units. Cone trace's targets.
#define SVO_IMG_CONE_DIFFUSE 0
#define SVO_IMG_CONE_GLOSSY 1
#define SVO_IMG_CONE_AO 2
#define SVO_IMG_CONE_VISIBILITY 3
// Direct light's target (direct_light_init, direct_light).
#define SVO_IMG_DIRECT 0
// Composite's targets.
#define SVO_IMG_COMPOSITE_LINEAR 0
#define SVO_IMG_COMPOSITE_DISPLAY 1
// Anti-aliasing's output (render/fxaa.comp).
#define SVO_IMG_FXAA_OUTPUT 0
// The brick pool's textures (BrickPool::bindImages, four units from ALBEDO): border transfer,
// mipmap.
#define SVO_IMG_BRICK_ALBEDO 0
#define SVO_IMG_BRICK_NORMAL 1
#define SVO_IMG_BRICK_EMISSION 2
#define SVO_IMG_BRICK_OPACITY 3
// The six radiance directions (RadiancePool::bindImages, lib/radiance_images.glsl, and the
// dense store's, lib/dense_images.glsl).
#define SVO_IMG_RADIANCE_XP 0
#define SVO_IMG_RADIANCE_XN 1
#define SVO_IMG_RADIANCE_YP 2
#define SVO_IMG_RADIANCE_YN 3
#define SVO_IMG_RADIANCE_ZP 4
#define SVO_IMG_RADIANCE_ZN 5
// The leaves' radiance colour (RadiancePool::leafColour, radiance_leaves.comp).
#define SVO_IMG_RADIANCE_LEAF 6
// Light injection: the shadow map's positions and normals, the dense store's voxel index.
#define SVO_IMG_LIGHT_POSITION 0
#define SVO_IMG_LIGHT_NORMAL 1
#define SVO_IMG_LIGHT_DENSE_INDEX 2
// Dense store fill (dense_mark, dense_slot, dense_accumulate, dense_resolve).
#define SVO_IMG_DENSE_INDEX 0
#define SVO_IMG_DENSE_ALBEDO 1
#define SVO_IMG_DENSE_NORMAL 2
#define SVO_IMG_DENSE_EMISSION 3
#define SVO_IMG_DENSE_OCCUPANCY 4
// Dense occupancy pyramid (dense_occupancy.comp): the level written.
#define SVO_IMG_OCCUPANCY_PYRAMID 0
// Demo voxels view (demo/voxels.comp).
#define SVO_IMG_DEMO_VOXELS 0
// test/packed_float.comp: the R11F_G11F_B10F image its quantized values are stored in.
#define SVO_IMG_TEST_PACKED_FLOAT 0

#ifdef __cplusplus
// The host binds these runs in loops or from a first unit.
static_assert(SVO_TEX_VOXEL_NORMAL == SVO_TEX_VOXEL_ALBEDO + 1 &&
                  SVO_TEX_VOXEL_EMISSION == SVO_TEX_VOXEL_ALBEDO + 2 &&
                  SVO_TEX_VOXEL_OPACITY == SVO_TEX_VOXEL_ALBEDO + 3,
              "BrickPool::bindSamplers binds four consecutive units");
static_assert(SVO_IMG_BRICK_NORMAL == SVO_IMG_BRICK_ALBEDO + 1 &&
                  SVO_IMG_BRICK_EMISSION == SVO_IMG_BRICK_ALBEDO + 2 &&
                  SVO_IMG_BRICK_OPACITY == SVO_IMG_BRICK_ALBEDO + 3,
              "BrickPool::bindImages binds four consecutive units");
static_assert(SVO_TEX_RADIANCE_XN == SVO_TEX_RADIANCE_XP + 1 &&
                  SVO_TEX_RADIANCE_YP == SVO_TEX_RADIANCE_XP + 2 &&
                  SVO_TEX_RADIANCE_YN == SVO_TEX_RADIANCE_XP + 3 &&
                  SVO_TEX_RADIANCE_ZP == SVO_TEX_RADIANCE_XP + 4 &&
                  SVO_TEX_RADIANCE_ZN == SVO_TEX_RADIANCE_XP + 5,
              "the six radiance directions are bound as six consecutive units");
static_assert(SVO_TEX_CONE_XN == SVO_TEX_CONE_XP + 1 && SVO_TEX_CONE_YP == SVO_TEX_CONE_XP + 2 &&
                  SVO_TEX_CONE_YN == SVO_TEX_CONE_XP + 3 &&
                  SVO_TEX_CONE_ZP == SVO_TEX_CONE_XP + 4 && SVO_TEX_CONE_ZN == SVO_TEX_CONE_XP + 5,
              "the cones' six directions are bound as six consecutive units");
static_assert(SVO_IMG_RADIANCE_XN == SVO_IMG_RADIANCE_XP + 1 &&
                  SVO_IMG_RADIANCE_YP == SVO_IMG_RADIANCE_XP + 2 &&
                  SVO_IMG_RADIANCE_YN == SVO_IMG_RADIANCE_XP + 3 &&
                  SVO_IMG_RADIANCE_ZP == SVO_IMG_RADIANCE_XP + 4 &&
                  SVO_IMG_RADIANCE_ZN == SVO_IMG_RADIANCE_XP + 5,
              "the six radiance directions are bound as six consecutive image units");
static_assert(SVO_TEX_COMPOSITE_GLOSSY == SVO_TEX_COMPOSITE_DIFFUSE + 1 &&
                  SVO_TEX_COMPOSITE_AO == SVO_TEX_COMPOSITE_DIFFUSE + 2,
              "CompositePass sets the bilinear sampler on the indirect parts' units in a loop");
#endif

#endif
