#version 460
// Fine culling: lists of tiles (tiled, deferred: 16 px, bounded by the tile's depth and its 2.5D
// depth mask) or of clusters (clustered: 32 px x exponential depth slice), a workgroup a block of
// them (kBlock below: one list, or four sharing a coarse tile). It tests only the coarse tile's
// list against each list's view-space box, depth mask (tiles) and frustum side planes (the box of
// a sub-frustum over a deep depth range is much wider than the frustum: the planes took a quarter
// off the courtyard's tile lists, 2026-12-25), and writes its lists packed, in one dispatch:
//  1. cull: the passing lights, in light order; the first K = cullSegments.z go to the list's
//     scratch (K a list), and the workgroup counts them all (where UL_SPEC_CULL_BITMASK is on,
//     GPUs' pick, from bitmasks of chunks of coarse entries, cullBlockByBits; else in steps,
//     cullBlock);
//  2. place: one invocation a list takes its first entry from the frame's counter
//     (atomicAdd on listState.entries) and reports an overflow (the lists want more entries than
//     the buffer holds, or the counter wrapped): the list is cut at the buffer's end and lists
//     past it are empty there (finishFrame grows the buffer and says record again);
//  3. copy: every invocation copies its share of the scratch into place;
//  4. only a list longer than K is culled a second time (the same test in the same order, so the
//     same lights), writing its lights from K on straight into place.
// The lists are packed end to end (memory is the frame's entries, not lists x the longest list),
// each list contiguous and in light order; which list comes first in the buffer varies.
// K is what the culler's scratch budget allows (culler_internal.h: at first 1/128 of the
// device-local heap within 64..512 MiB, at most 8192 a list; after a frame whose longest list
// passed K, the next power of two above it, within 1/64 of the heap), so lists cull twice only
// until the scratch has grown.
#include "lighting.glsl"
#include "culling.glsl"

// On CPU devices one subgroup (the culler picks): a workgroup's barriers cost llvmpipe a switch
// between its subgroups each, and one subgroup has none to switch to.
layout(local_size_x = UL_CULL_WORKGROUP, local_size_x_id = UL_SPEC_CULL_GROUP) in;
layout(constant_id = UL_SPEC_CULL_MODE) const uint kCullMode = 0u;
// Lights an invocation tests per step, consecutive in the coarse list (in the bitmask form, per
// iteration, a workgroup apart; at most UL_MAX_CULL_LANE_ITEMS; the culler's pick,
// culler_internal.h: GPUs 4, for the loads in flight; CPU devices 8, for llvmpipe's loop budget,
// shared_types.h, which counts steps: at one light a lane the 69k steps of a 550k-light coarse
// list ran past it, leaving the list's tail unwritten).
layout(constant_id = UL_SPEC_CULL_LANE_ITEMS) const uint kLaneItems = 1u;
// A workgroup culls a block of kBlock x kBlock lists, reading each coarse list entry and its
// sphere once for all of them and writing each list as a workgroup of its own would: tiles, a
// block of kBlock x kBlock tiles of one coarse tile (UL_COARSE_TILE_SIZE is a multiple of 2
// tiles); clusters, kBlock x kBlock consecutive depth slices of one tile (UL_CLUSTER_SLICES is a
// multiple of 4).
layout(constant_id = UL_SPEC_CULL_BLOCK) const uint kBlock = 1u;
const uint kBlockLists = kBlock * kBlock;
// 1: a coarse entry's rectangle of cells (culling.glsl's packCoarseEntry) is tested before its
// sphere is read, and against each list's cell; 0: every sphere is read (the lists are the same).
layout(constant_id = UL_SPEC_CULL_CELL_TEST) const uint kCellTest = 0u;
const uint kMaxBlockLists = UL_MAX_CULL_BLOCK * UL_MAX_CULL_BLOCK;
// n > 0: steps 1 and 4 test chunks of n x 32 of a coarse segment's entries in ordered_append.glsl's
// bitmask form, a bitmask a list of the block (cullBlockByBits); 0: steps of the workgroup's
// invocations x kLaneItems lights, an ordered append (two barriers) each (cullBlock).
layout(constant_id = UL_SPEC_CULL_BITMASK) const uint kBitmaskWords = 0u;
const uint kBitmaskChunk = kBitmaskWords * 32u;
// ordered_append.glsl's bits: a chunk's words for each of the block's lists (one word where off).
const uint kPassWords = kBitmaskWords == 0u ? 1u : kBitmaskWords;
#define UL_PASS_BITS_LISTS kBlockLists
#define UL_PASS_BITS_LIST_WORDS kPassWords
#include "ordered_append.glsl"
// Written and read back by the same workgroup (step 3): coherent, with a buffer barrier between.
layout(std430, set = 0, binding = UL_BINDING_LIST_SCRATCH) coherent buffer ScratchBlock { uint listScratch[]; };

// A step's passing lights of each of the block's lists, counted in 16-bit fields (x: lists 0 and 1,
// y: lists 2 and 3; a step passes at most the workgroup's invocations x UL_MAX_CULL_LANE_ITEMS a
// list, a bitmask chunk at most UL_CULL_BITMASK_CHUNK: light_culler.cpp asserts that both fit).
shared uvec2 sSubgroupBlockCounts[UL_COARSE_WORKGROUP];
UL_DEFINE_WORKGROUP_EXCLUSIVE_ADD(uvec2, workgroupExclusiveAdd2, sSubgroupBlockCounts)
shared uint sLength[kMaxBlockLists];  // each list's passing lights so far
shared uint sFirstEntry[kMaxBlockLists], sRoom[kMaxBlockLists], sWanted[kMaxBlockLists];  // step 2's results

// orderedAppend for the block's lists: n[q] of this invocation's items pass list q. Returns each
// list's position of this invocation's first passing item, and adds the step's items to sLength.
uvec4 orderedAppendBlock(uvec4 n) {
  uvec2 total;
  uvec4 slot;
  if (kBlockLists == 1u) {  // one list: one scan, as orderedAppend's
    slot = uvec4(workgroupExclusiveAdd(n.x, total.x), 0u, 0u, 0u);
  } else {
    uvec2 offset = workgroupExclusiveAdd2(uvec2(n.x | (n.y << 16u), n.z | (n.w << 16u)), total);
    slot = uvec4(offset.x & 0xFFFFu, offset.x >> 16u, offset.y & 0xFFFFu, offset.y >> 16u);
  }
  for (uint q = 0u; q < kMaxBlockLists; ++q)
    if (q < kBlockLists) slot[q] += sLength[q];  // read after that call's barriers, before the one below
  barrier();
  if (gl_LocalInvocationIndex == 0u) {
    sLength[0] += total.x & 0xFFFFu;
    if (kBlockLists > 1u) {
      sLength[1] += total.x >> 16u;
      sLength[2] += total.y & 0xFFFFu;
      sLength[3] += total.y >> 16u;
    }
  }
  if (kOneSubgroup) barrier();  // else the next step's scan has barriers before its read
  return slot;
}

// A list's region: its screen rectangle and depth range, as the culling test reads them.
struct ListRegion {
  TileBox box;
  TileBox rays;  // tiles: the rectangle's corner rays (tileRays), for the box over a light's marked bins
  FrustumPlanes planes;  // the rectangle's side planes: the box of a tile deep in view is much wider than its frustum
  float z0, z1;
  uint tileMask;
  uvec2 cell;   // its cell of the coarse tile (coarse entries' rectangles)
  bool exists;  // a block's tile past the grid's edge has no list
};

// Whether the light of view sphere s passes the region's tests: its box; tiles, then their depth
// mask, their frustum's side planes and the box over the marked bins the light's depth meets;
// clusters, then their side planes.
bool sphereTouchesRegion(vec4 s, ListRegion region) {
  if (!region.exists || region.z0 > region.z1) return false;  // past the edge, or no surface in the tile
  if (!sphereTouchesBox(s, region.box)) return false;
  if (kCullMode == 0u) {
    uint marked = depthMaskOfRange(-s.z - s.w, -s.z + s.w, region.z0, region.z1) & region.tileMask;
    if (marked == 0u || !sphereTouchesSidePlanes(s, region.planes)) return false;
    // The box over the marked bins the light's depth range meets, not over the tile's whole
    // range (2026-12-25: 92.1 -> 86.7 entries a tile, courtyard, 100k lights, 1920x1080).
    vec2 z = depthBinsRange(uint(findLSB(marked)), uint(findMSB(marked)), region.z0, region.z1);
    return sphereTouchesBox(s, boxOfRays(region.rays, z.x, z.y));
  }
  return sphereTouchesSidePlanes(s, region.planes);
}

// The block's lists that coarse entry `entry` (its light's view sphere s) passes, a bit each (bit
// q: list q); 0 where the entry's cells (the cell test) or the block's box miss the block.
uint listsPassed(uint entry, ListRegion regions[kMaxBlockLists], TileBox blockBox, uvec4 blockCells) {
  // Most of a coarse tile's lights reach none of the block's cells: no sphere to read
  // (where the cell test is on: light_culler.cpp says why it is off by default).
  if (kCellTest != 0u && !coarseEntryMeetsCells(entry, blockCells.xy, blockCells.zw)) return 0u;
  vec4 s = viewSpheres[coarseEntryLight(entry)];
  // The sphere a little larger (by far more than the rounding of the two boxes' corners): this
  // test only saves work; the regions' own tests decide the lists.
  if (kBlockLists > 1u && !sphereTouchesBox(vec4(s.xyz, s.w * 1.0001 + 1.0e-5 * (abs(s.z) + 1.0)), blockBox)) return 0u;
  uint passed = 0u;
  for (uint q = 0u; q < kMaxBlockLists; ++q)
    if (q < kBlockLists && (kCellTest == 0u || coarseEntryMeetsCells(entry, regions[q].cell, regions[q].cell)) &&
        sphereTouchesRegion(s, regions[q])) passed |= 1u << q;
  return passed;
}

// Light i at slot `slot` of a list: toScratch, slots below `kept` to the scratch at scratchBase;
// else slots from `kept` up to `room` to lightLists at firstEntry.
void writeListLight(bool toScratch, uint i, uint slot, uint kept, uint scratchBase, uint firstEntry, uint room) {
  if (toScratch) {
    if (slot < kept) listScratch[scratchBase + slot] = i;
  } else {
    if (slot >= kept && slot < room) lightLists[firstEntry + slot] = i;
  }
}

// Steps 1 and 4: the coarse tile's segments in order, so each list stays sorted by light index.
// (Reading a chunk of segments as one list, a binary search a lane finding each entry's segment,
// cost lavapipe 20% more culling at 10k courtyard lights, 6b44aa2: reverted; a segment holds about
// one step of lights in the courtyard at 100k and 1M, so a GPU would gain little.)
// The lights that pass list q get its slots 0, 1, ... in light order; toScratch: slots below `kept`
// go to the scratch at scratchBase[q]; else slots from `kept` up to room[q] go to lightLists at
// firstEntry[q].
// blockBox: a box that holds every region's box (the block's rectangle over its depth range), so
// that a light missing it misses them all and is tested once, not once a list.
// blockCells: the cells of the coarse tile the block's lists cover (the entries' rectangles).
void cullBlock(ListRegion regions[kMaxBlockLists], TileBox blockBox, uvec4 blockCells, uint coarse, bool anyRegion,
               bool toScratch, uint kept, uvec4 scratchBase, uvec4 firstEntry, uvec4 room) {
  uint coarseTiles = frame.cullCapacity.z * frame.cullCapacity.w;
  uint segments = frame.cullSegments.x;
  for (uint segment = 0u; segment < segments && anyRegion; ++segment) {
    uint coarseList = coarse * segments + segment;
    uint coarseCount = coarseData[coarseList];
    uint coarseBase = coarseTiles * segments + coarseList * frame.cullCapacity.x;
    for (uint first = 0u; first < coarseCount; first += gl_NumSubgroups * gl_SubgroupSize * kLaneItems) {
      uint k0 = first + stepLane() * kLaneItems;
      // Each light index and sphere is read once (loops of a constant bound, unrolled: the array
      // stays in registers). Bit q * UL_MAX_CULL_LANE_ITEMS + j: light j passes list q.
      uint lights[UL_MAX_CULL_LANE_ITEMS];
      uint passMask = 0u;
      for (uint j = 0u; j < uint(UL_MAX_CULL_LANE_ITEMS); ++j) {
        if (j >= kLaneItems || k0 + j >= coarseCount) continue;
        uint entry = coarseData[coarseBase + k0 + j];
        lights[j] = coarseEntryLight(entry);
        uint passed = listsPassed(entry, regions, blockBox, blockCells);
        for (uint q = 0u; q < kMaxBlockLists; ++q)
          if ((passed & (1u << q)) != 0u) passMask |= 1u << (q * uint(UL_MAX_CULL_LANE_ITEMS) + j);
      }
      uvec4 n = uvec4(0u);
      for (uint q = 0u; q < kMaxBlockLists; ++q)
        if (q < kBlockLists) n[q] = uint(bitCount(bitfieldExtract(passMask, int(q * uint(UL_MAX_CULL_LANE_ITEMS)), UL_MAX_CULL_LANE_ITEMS)));
      uvec4 slot = orderedAppendBlock(n);
      for (uint q = 0u; q < kMaxBlockLists; ++q) {
        if (q >= kBlockLists) continue;
        for (uint j = 0u; j < uint(UL_MAX_CULL_LANE_ITEMS); ++j) {
          if (j >= kLaneItems || (passMask & (1u << (q * uint(UL_MAX_CULL_LANE_ITEMS) + j))) == 0u) continue;
          writeListLight(toScratch, lights[j], slot[q], kept, scratchBase[q], firstEntry[q], room[q]);
          ++slot[q];
        }
      }
    }
  }
}

// Steps 1 and 4 as cullBlock's, in the bitmask form: each coarse segment in chunks of
// kBitmaskChunk entries, every invocation testing entries of the chunk, stride the workgroup, with
// no barrier between them (so each keeps its loads in flight), against each of the block's
// regions; then each list's passing lights appended in order (the block's counts in one scan).
void cullBlockByBits(ListRegion regions[kMaxBlockLists], TileBox blockBox, uvec4 blockCells, uint coarse,
                     bool toScratch, uint kept, uvec4 scratchBase, uvec4 firstEntry, uvec4 room) {
  uint coarseTiles = frame.cullCapacity.z * frame.cullCapacity.w;
  uint segments = frame.cullSegments.x;
  uint group = gl_NumSubgroups * gl_SubgroupSize;
  for (uint segment = 0u; segment < segments; ++segment) {
    uint coarseList = coarse * segments + segment;
    uint coarseCount = coarseData[coarseList];
    uint coarseBase = coarseTiles * segments + coarseList * frame.cullCapacity.x;
    for (uint first = 0u; first < coarseCount; first += kBitmaskChunk) {
      uint chunkEntries = min(kBitmaskChunk, coarseCount - first);
      uint words = (chunkEntries + 31u) / 32u;
      clearPassBits(words);
      barrier();
      // kLaneItems entries an iteration, a workgroup apart (each load coalesced), their loads
      // issued before any test (loops of a constant bound, unrolled).
      for (uint k0 = stepLane(); k0 < chunkEntries; k0 += group * kLaneItems) {
        uint entries[UL_MAX_CULL_LANE_ITEMS];
        for (uint j = 0u; j < uint(UL_MAX_CULL_LANE_ITEMS); ++j)
          if (j < kLaneItems && k0 + j * group < chunkEntries) entries[j] = coarseData[coarseBase + first + k0 + j * group];
        for (uint j = 0u; j < uint(UL_MAX_CULL_LANE_ITEMS); ++j) {
          uint k = k0 + j * group;
          if (j >= kLaneItems || k >= chunkEntries) continue;
          uint passed = listsPassed(entries[j], regions, blockBox, blockCells);
          for (uint q = 0u; q < kMaxBlockLists; ++q)
            if ((passed & (1u << q)) != 0u) markPassBit(q, k);
        }
      }
      barrier();
      uvec2 run = passBitsRun(words);
      uvec4 passing = uvec4(0u);
      for (uint q = 0u; q < kMaxBlockLists; ++q)
        if (q < kBlockLists) passing[q] = passBitsCount(q, run);
      uvec4 slot = orderedAppendBlock(passing);
      for (uint q = 0u; q < kMaxBlockLists; ++q) {
        if (q >= kBlockLists) continue;
        for (uint w = run.x; w < run.y; ++w)
          for (uint bits = passBits(q, w); bits != 0u; bits &= bits - 1u) {
            uint i = coarseEntryLight(coarseData[coarseBase + first + w * 32u + uint(findLSB(bits))]);
            writeListLight(toScratch, i, slot[q]++, kept, scratchBase[q], firstEntry[q], room[q]);
          }
      }
      barrier();  // every run read before the next chunk clears the bits
    }
  }
}

// The cell (x, y: tile, z: depth slice) of the block's list q, and whether the grid has it.
uvec3 blockCell(uint q) {
  uvec3 id = gl_WorkGroupID;  // tiles: x, y the block; clusters: x, y the tile, z the block of slices
  if (kCullMode == 0u) return uvec3(id.xy * kBlock + uvec2(q % kBlock, q / kBlock), 0u);
  return uvec3(id.xy, id.z * kBlockLists + q);
}
bool cellExists(uint q, uvec3 cell) {
  return q < kBlockLists && cell.x < frame.cullGrid.x && cell.y < frame.cullGrid.y && cell.z < frame.cullGrid.z;
}
uint listOfCell(uvec3 cell) { return (cell.z * frame.cullGrid.y + cell.y) * frame.cullGrid.x + cell.x; }

void main() {
  uint lists = listCount();
  uint tileSize = frame.cullGrid.w;
  uint kept = frame.cullSegments.z;
  uvec2 coarseXY = blockCell(0u).xy * tileSize / uint(UL_COARSE_TILE_SIZE);
  uint coarse = coarseXY.y * frame.cullCapacity.z + coarseXY.x;
  ListRegion regions[kMaxBlockLists];
  uvec4 scratchBase = uvec4(0u);
  bool anyRegion = false;
  vec2 blockP0 = vec2(3.0e38), blockP1 = vec2(0.0);
  uvec4 blockCells = uvec4(0xFFFFFFFFu, 0xFFFFFFFFu, 0u, 0u);  // first x, y; last x, y
  uint cellsPerCoarse = uint(UL_COARSE_TILE_SIZE) / tileSize;
  float blockZ0 = 3.0e38, blockZ1 = 0.0;
  for (uint q = 0u; q < kMaxBlockLists; ++q) {
    uvec3 cell = blockCell(q);
    uvec2 t = cell.xy;
    uint slice = cell.z;
    ListRegion region;
    region.exists = cellExists(q, cell);
    region.tileMask = 0xFFFFFFFFu;
    region.cell = t % cellsPerCoarse;
    region.z0 = 1.0;
    region.z1 = 0.0;
    if (region.exists) {
      scratchBase[q] = listOfCell(cell) * kept;
      if (kCullMode == 0u) {
        uint tile = t.y * frame.cullGrid.x + t.x;
        region.z0 = uintBitsToFloat(tileDepthData[tile * 4u + 0u]);
        region.z1 = uintBitsToFloat(tileDepthData[tile * 4u + 1u]);
        region.tileMask = tileDepthData[tile * 4u + 2u];
      } else {
        region.z0 = sliceNear(slice);
        region.z1 = slice + 1u == uint(UL_CLUSTER_SLICES) ? frame.projection.y * 1.001 : sliceNear(slice + 1u);
        if (slice == 0u) region.z0 = 0.0;
      }
      vec2 p0 = vec2(t * tileSize);
      vec2 p1 = min(p0 + float(tileSize), frame.viewport.xy);
      region.rays = tileRays(p0, p1);
      region.box = boxOfRays(region.rays, region.z0, region.z1);
      region.planes = frustumPlanes(p0, p1);
      if (region.z0 <= region.z1) {
        anyRegion = true;
        blockCells.xy = min(blockCells.xy, region.cell);
        blockCells.zw = max(blockCells.zw, region.cell);
        blockP0 = min(blockP0, p0);
        blockP1 = max(blockP1, p1);
        blockZ0 = min(blockZ0, region.z0);
        blockZ1 = max(blockZ1, region.z1);
      }
    }
    regions[q] = region;
  }

  // The block's box (one list: unused). tileBox is monotonic in the rectangle and the depth
  // range, so it holds each region's box.
  TileBox blockBox = TileBox(vec3(0.0), vec3(0.0));
  if (kBlockLists > 1u && anyRegion) blockBox = tileBox(blockP0, blockP1, blockZ0, blockZ1);

  // 1. Cull into the scratch, counting the lists.
  uint group = gl_NumSubgroups * gl_SubgroupSize;
  for (uint b = gl_LocalInvocationIndex; b < kMaxBlockLists; b += group) sLength[b] = 0u;
  barrier();
  if (kBitmaskWords != 0u) {
    if (anyRegion) cullBlockByBits(regions, blockBox, blockCells, coarse, true, kept, scratchBase, uvec4(0u), uvec4(0u));
  } else {
    cullBlock(regions, blockBox, blockCells, coarse, anyRegion, true, kept, scratchBase, uvec4(0u), uvec4(0u));
  }
  barrier();

  // 2. Each list's place, by one invocation. An empty list takes no entries (and no atomic): entry 0, length 0.
  for (uint b = gl_LocalInvocationIndex; b < kMaxBlockLists; b += group) {
    uint wanted = sLength[b];
    sLength[b] = 0u;  // for step 4
    uint capacity = frame.cullCapacity.y;
    uint firstEntry = 0u;
    if (wanted > 0u) {
      firstEntry = atomicAdd(listState.entries, wanted);
      bool wrapped = firstEntry + wanted < firstEntry;  // the frame wants 2^32 entries or more
      if (wrapped) atomicOr(listState.overflow, UL_LIST_OVERFLOW_WRAPPED);
      if (wrapped || firstEntry + wanted > capacity) atomicOr(listState.overflow, UL_LIST_OVERFLOW_CUT);
      atomicMax(listState.maxListLength, wanted);
      if (wanted > frame.cullSegments.z) atomicAdd(listState.longLists, 1u);
      firstEntry = min(firstEntry, capacity);
    }
    uint room = min(wanted, capacity - firstEntry);  // what the buffer holds of it
    uvec3 cell = blockCell(b);
    if (cellExists(b, cell)) {
      // What the shading reads: the list's first entry and its length as written, both within the buffer.
      uint l = listOfCell(cell);
      lightListCounts[l] = room;
      lightListCounts[lists + l] = firstEntry;
    }
    sFirstEntry[b] = firstEntry;
    sRoom[b] = room;
    sWanted[b] = wanted;
  }
  memoryBarrierBuffer();  // the scratch writes of step 1, for step 3's reads by other invocations
  barrier();
  uvec4 firstEntry = uvec4(0u), room = uvec4(0u);
  bool anyLong = false;
  for (uint b = 0u; b < kMaxBlockLists; ++b) {
    if (b >= kBlockLists) continue;
    firstEntry[b] = sFirstEntry[b];
    room[b] = sRoom[b];
    anyLong = anyLong || (sWanted[b] > kept && room[b] > kept);
  }

  // 3. The scratch into place, spread over the workgroup.
  for (uint b = 0u; b < kMaxBlockLists; ++b) {
    if (b >= kBlockLists) continue;
    uint copied = min(room[b], kept);
    for (uint k = stepLane(); k < copied; k += group) lightLists[firstEntry[b] + k] = listScratch[scratchBase[b] + k];
  }

  // 4. A list longer than the scratch: culled again, its lights from slot K on written in place
  // (the block's other lists write nothing there: their room is at most K).
  if (anyLong) {
    if (kBitmaskWords != 0u)
      cullBlockByBits(regions, blockBox, blockCells, coarse, false, kept, uvec4(0u), firstEntry, room);
    else
      cullBlock(regions, blockBox, blockCells, coarse, anyRegion, false, kept, uvec4(0u), firstEntry, room);
  }
}
