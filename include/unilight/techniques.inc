// The lighting techniques, one line each, in the order the CLI lists them. This list is the one
// registration: UNILIGHT_TECHNIQUE(Id) makes unilight::Technique::Id (technique.h) and the
// registry's entry (src/techniques/registry.cpp), which calls techniques::describe<Id>(), defined
// in the technique's own folder with its name, description, culled flag and factory. Adding a
// technique: its folder under src/techniques/ and one line here (docs/library.md).
// Include with UNILIGHT_TECHNIQUE defined; no include guard, by design.
UNILIGHT_TECHNIQUE(Vertex)             // per-vertex lighting, every light
UNILIGHT_TECHNIQUE(Normalmap)          // normal-mapped forward passes, K lights a pass
UNILIGHT_TECHNIQUE(Unified)            // the article's per-pixel loop over every light (brute force)
UNILIGHT_TECHNIQUE(UnifiedCulled)      // the per-pixel loop over per-draw light lists culled on the CPU
UNILIGHT_TECHNIQUE(Tiled)              // Forward+: depth pre-pass, 16x16 tiles culled in compute
UNILIGHT_TECHNIQUE(Clustered)          // 32x32 tiles x 24 depth slices culled in compute, no pre-pass
UNILIGHT_TECHNIQUE(Deferred)           // G-buffer raster, tiled culling and lighting in compute
UNILIGHT_TECHNIQUE(Visibility)         // visibility buffer, tiled culling, attribute fetch and lighting in compute
UNILIGHT_TECHNIQUE(VisibilityCompute)  // visibility, with the raster in compute too (64-bit atomics)
