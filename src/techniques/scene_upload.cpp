// The renderer's scene upload: geometry, materials and textures onto the GPU once, with the
// samplers and the frame-uniform buffer every technique reads through the frame set. The lights
// are uploaded every frame by GpuLights (src/lights/); the frame loop is renderer.cpp.
#include <algorithm>
#include <cstring>

#include <fmt/format.h>

#include "techniques/renderer.h"

namespace unilight::techniques {

void TechniqueRenderer::uploadScene() {
  vertices_ = gpu::createBufferWithData(device_, scene_.vertices.data(), scene_.vertices.size() * sizeof(Vertex),
                                        VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                        "vertices");
  indices_ = gpu::createBufferWithData(device_, scene_.indices.data(), scene_.indices.size() * sizeof(uint32_t),
                                       VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                       "indices");

  std::vector<gs::GpuMaterial>& materials = gpuMaterials_;
  materials.clear();
  for (const Material& m : scene_.materials) {
    // glTF's doubleSided lights a back face with the normal reversed; the built-in scenes (no
    // physical materials) keep the seed's way, both faces lit with the front's normal.
    const bool reverseBackFaces = m.doubleSided && scene_.physicalMaterials;
    materials.push_back({m.baseColorFactor,
                         glm::vec4(m.normalScale, m.shininess, m.specularStrength, m.alphaCutoff),
                         glm::uvec4(m.baseColorTexture, m.normalTexture, m.metallicRoughnessTexture, m.occlusionTexture),
                         glm::vec4(m.metallicFactor, m.roughnessFactor, m.occlusionStrength, 0.0f),
                         glm::vec4(m.emissiveFactor, 0.0f),
                         glm::uvec4(uint32_t(m.alphaMode), reverseBackFaces ? 1u : 0u, m.emissiveTexture, 0u)});
  }
  materials_ = gpu::createBufferWithData(device_, materials.data(), materials.size() * sizeof(gs::GpuMaterial),
                                         VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "materials");

  for (size_t i = 0; i < scene_.textures.size(); ++i) {
    const Texture& t = scene_.textures[i];
    gpu::ImageDesc desc;
    desc.width = t.width;
    desc.height = t.height;
    desc.mipLevels = uint32_t(t.mips.size());
    desc.format = t.srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM;
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    gpu::Image image(device_, desc, fmt::format("texture {} ({}x{})", i, t.width, t.height));
    size_t total = 0;
    for (const auto& m : t.mips) total += m.size();
    gpu::Buffer staging(device_, total, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, gpu::MemoryUse::Upload,
                        "texture staging");
    std::vector<VkBufferImageCopy> regions;
    size_t offset = 0;
    for (uint32_t level = 0; level < t.mips.size(); ++level) {
      std::memcpy(static_cast<uint8_t*>(staging.mapped()) + offset, t.mips[level].data(),
                  t.mips[level].size());
      VkBufferImageCopy r{};
      r.bufferOffset = offset;
      r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
      r.imageExtent = {std::max(1u, t.width >> level), std::max(1u, t.height >> level), 1};
      regions.push_back(r);
      offset += t.mips[level].size();
    }
    VkCommandBuffer cmd = device_.beginOneShot();
    gpu::imageBarrier(cmd, image.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                      VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0,
                      VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    vkCmdCopyBufferToImage(cmd, staging.handle(), image.handle(),
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, uint32_t(regions.size()),
                           regions.data());
    gpu::imageBarrier(cmd, image.handle(), VK_IMAGE_ASPECT_COLOR_BIT,
                      VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                      VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
                          VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT,
                      VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    device_.submitOneShot(cmd);
    textures_.push_back(std::move(image));
  }
  materialSampler_ = gpu::Sampler(device_, VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_REPEAT, true);
  pointSampler_ = gpu::Sampler(device_, VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, false);  // countLightsInRange's depth
  frameUniforms_ = gpu::Buffer(device_, sizeof(gs::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                               gpu::MemoryUse::Upload, "frame uniforms");
}

}  // namespace unilight::techniques
