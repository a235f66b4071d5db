// vk_renderer.cpp - the Vulkan 1.2 backend over the draw plan (ppom/render_plan.h): descriptor set
// layouts from the binding table (ppom/bindings.h), a pipeline per (variant, language, cull,
// blend, colour writes), set 1 made once per primitive, set 0 per pass of each frame, an offscreen
// colour and depth image read back after every frame; with hidden-fragment culling, one render
// pass per group of phases and the depth copies between them. Every decision is the plan's; this
// file only spells it in Vulkan.
#include <ppom/vk_renderer.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <ctime>
#include <map>

#include <ppom/bindings.h>
#include <ppom/render_plan.h>

#include "vk_context.h"

namespace ppom {

// The SPIR-V modules the build made (runtime/CMakeLists.txt), keyed "glsl/<variant file>" and
// "hlsl/<variant file>" (variantFileName). Defined in the generated spirv_embed.cpp.
const std::map<std::string, std::vector<uint32_t>>& embeddedSpirvModules();

namespace {

using namespace vk;

constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;  // as the GL tools' RGBA8 framebuffer
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
constexpr VkShaderStageFlags kStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

double processCpuMilliseconds()
{
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

VkDescriptorType descriptorType(ResourceKind kind)
{
    switch (kind) {
    case ResourceKind::UniformBlock: return VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    case ResourceKind::ReadOnlyBuffer:
    case ResourceKind::ReadWriteBuffer: return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    case ResourceKind::Texture: break;
    }
    return VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
}

VkSamplerAddressMode addressMode(Wrap w)
{
    return w == Wrap::Clamp ? VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE
           : w == Wrap::Mirror ? VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT
                               : VK_SAMPLER_ADDRESS_MODE_REPEAT;
}

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, uint32_t level, uint32_t levels,
                  VkImageLayout from, VkImageLayout to, VkPipelineStageFlags srcStage, VkAccessFlags srcAccess,
                  VkPipelineStageFlags dstStage, VkAccessFlags dstAccess)
{
    VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
    b.srcAccessMask = srcAccess;
    b.dstAccessMask = dstAccess;
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {aspect, level, levels, 0, 1};
    vkCmdPipelineBarrier(cmd, srcStage, dstStage, 0, 0, nullptr, 0, nullptr, 1, &b);
}

// A texture: its image (every level filled) and the sampler that reads it.
struct Texture2D {
    vk::Image image;
    VkSampler sampler = VK_NULL_HANDLE;
};

struct GpuPrimitive {
    Buffer buffers[kPrimitiveBufferCount];
    Buffer materialBlock;
    Buffer hullIndices;  // index buffer: DrawLists::hullIndices
    VkDescriptorSet primitiveSet = VK_NULL_HANDLE;  // set 1
};

class VkRendererImpl final : public VkRenderer {
public:
    VkRendererImpl(const CookedScene& scene, const VkRendererOptions& options)
        : scene_(scene), resources_(prepareScene(scene)), context_(options.validation), validation_(options.validation)
    {
        context_.requireFormat(VK_FORMAT_R16_UNORM, VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT,
                               "the height map (R16 unorm, filtered)");
        context_.requireFormat(VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_FEATURE_BLIT_SRC_BIT | VK_FORMAT_FEATURE_BLIT_DST_BIT,
                               "material maps (sRGB RGBA8, mip levels made by blits)");
        createLayouts();
        clearPass_ = createRenderPass(VK_ATTACHMENT_LOAD_OP_CLEAR, VK_ATTACHMENT_LOAD_OP_CLEAR);
        keepAllPass_ = createRenderPass(VK_ATTACHMENT_LOAD_OP_LOAD, VK_ATTACHMENT_LOAD_OP_LOAD);
        uploadScene();
    }

    ~VkRendererImpl() override
    {
        VkDevice d = context_.device();
        vkDeviceWaitIdle(d);
        for (auto& [key, pipeline] : pipelines_) vkDestroyPipeline(d, pipeline, nullptr);
        for (auto& [key, module] : modules_) vkDestroyShaderModule(d, module, nullptr);
        for (auto& [key, sampler] : samplers_) vkDestroySampler(d, sampler, nullptr);
        for (GpuPrimitive& p : primitives_) {
            for (Buffer& b : p.buffers) context_.destroy(b);
            context_.destroy(p.materialBlock);
            context_.destroy(p.hullIndices);
        }
        for (Texture2D& t : heightMaps_) context_.destroy(t.image);
        for (Texture2D& t : materialMaps_) context_.destroy(t.image);
        context_.destroy(flatMap_.image);
        context_.destroy(whiteMap_.image);
        for (Buffer& b : maxMips_) context_.destroy(b);
        context_.destroy(flatMaxMip_);
        context_.destroy(frameBlocks_);
        context_.destroy(counters_);
        destroyTarget();
        vkDestroyDescriptorPool(d, framePool_, nullptr);
        vkDestroyDescriptorPool(d, primitivePool_, nullptr);
        for (VkRenderPass pass : {clearPass_, keepAllPass_}) vkDestroyRenderPass(d, pass, nullptr);
        vkDestroyPipelineLayout(d, pipelineLayout_, nullptr);
        for (VkDescriptorSetLayout l : setLayouts_) vkDestroyDescriptorSetLayout(d, l, nullptr);
    }

    bool render(const Camera& camera, const DirectionalLight& light, const RenderSettings& settings, int width, int height,
                FrameStats* stats, std::string& error) override
    {
        if (!settings.costProbe.empty()) {
            error = "cost probes (RenderSettings::costProbe) are for the OpenGL backend's GLSL only";
            return false;
        }
        try {
            size_t messagesBefore = context_.validationMessageCount();
            FramePlan plan = planFrame(scene_, resources_, camera, light, settings, width, height, ClipDepth::ZeroToOne);
            ensureTarget(uint32_t(width), uint32_t(height));
            if (plan.cullHiddenFragments) ensureCullDepth();
            for (const Draw& draw : plan.draws)
                for (const Pass& pass : draw.passes) pipeline(pass, settings.shaders);  // built before the clock starts
            FrameStats frame = plan.counts;
            std::memset(counters_.mapped, 0, size_t(counters_.size));
            writeFrameBlocks(plan);
            auto start = std::chrono::steady_clock::now();
            double cpuStart = processCpuMilliseconds();
            context_.submitAndWait([&](VkCommandBuffer cmd) { recordFrame(cmd, plan, settings.shaders); });
            frame.wallMilliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            frame.cpuMilliseconds = processCpuMilliseconds() - cpuStart;
            uint32_t counters[PPOM_COUNTER_SLOTS];
            std::memcpy(counters, counters_.mapped, sizeof counters);
            readShaderCounters(counters, frame);
            if (stats) *stats = frame;
            if (validation_ && context_.validationMessageCount() > messagesBefore) {
                error = context_.validationMessages()[messagesBefore];
                return false;
            }
            return true;
        } catch (const Failure& f) {
            error = f.message;
            return false;
        }
    }

    std::vector<uint8_t> readColor() const override
    {
        const auto* p = static_cast<const uint8_t*>(colorReadback_.mapped);
        return std::vector<uint8_t>(p, p + size_t(width_) * height_ * 4);
    }

    std::vector<float> readDepth() const override
    {
        const auto* p = static_cast<const float*>(depthReadback_.mapped);
        return std::vector<float>(p, p + size_t(width_) * height_);
    }

    std::string deviceName() const override { return context_.deviceName(); }
    const std::vector<std::string>& validationMessages() const override { return context_.validationMessages(); }

private:
    // ---- layouts, render pass, pipelines ----

    // One descriptor set layout per set of the binding table; every binding visible to both stages.
    void createLayouts()
    {
        std::vector<VkDescriptorSetLayoutBinding> sets[2];
        for (const ResourceBinding& r : kResourceBindings)
            sets[r.set].push_back({uint32_t(r.binding), descriptorType(r.kind), 1, kStages, nullptr});
        for (auto& bindings : sets) {
            VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
            info.bindingCount = uint32_t(bindings.size());
            info.pBindings = bindings.data();
            VkDescriptorSetLayout layout;
            PPOM_VK_CHECK(vkCreateDescriptorSetLayout(context_.device(), &info, nullptr, &layout));
            setLayouts_.push_back(layout);
        }
        VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
        info.setLayoutCount = uint32_t(setLayouts_.size());
        info.pSetLayouts = setLayouts_.data();
        PPOM_VK_CHECK(vkCreatePipelineLayout(context_.device(), &info, nullptr, &pipelineLayout_));
    }

    // Colour and depth cleared or loaded, both kept for the copies that follow in the same
    // submission (the depth copies of hidden-fragment culling, the readback). The three passes a
    // frame may use differ only in their load operations, so one framebuffer and every pipeline
    // serve all of them (render pass compatibility). A loaded attachment comes from the previous
    // pass's final layout.
    VkRenderPass createRenderPass(VkAttachmentLoadOp colorLoad, VkAttachmentLoadOp depthLoad)
    {
        VkAttachmentDescription attachments[2] = {};
        attachments[0].format = kColorFormat;
        attachments[1].format = kDepthFormat;
        attachments[0].loadOp = colorLoad;
        attachments[1].loadOp = depthLoad;
        for (VkAttachmentDescription& a : attachments) {
            a.samples = VK_SAMPLE_COUNT_1_BIT;
            a.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
            a.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
            a.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
            a.initialLayout = a.loadOp == VK_ATTACHMENT_LOAD_OP_LOAD ? VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL : VK_IMAGE_LAYOUT_UNDEFINED;
            a.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
        }
        VkAttachmentReference color{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
        VkAttachmentReference depth{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
        VkSubpassDescription subpass{};
        subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
        subpass.colorAttachmentCount = 1;
        subpass.pColorAttachments = &color;
        subpass.pDepthStencilAttachment = &depth;
        const VkPipelineStageFlags attachmentStages = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                                                      VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
        const VkAccessFlags attachmentAccess = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT |
                                               VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
        VkSubpassDependency dependencies[2] = {};
        // The copies before the pass (the previous frame's readback, this frame's depth copies)
        // read the images this pass clears or loads and writes.
        dependencies[0] = {VK_SUBPASS_EXTERNAL, 0, VK_PIPELINE_STAGE_TRANSFER_BIT, attachmentStages, VK_ACCESS_TRANSFER_READ_BIT,
                           attachmentAccess, 0};
        // The readback copies after the pass read what it wrote.
        dependencies[1] = {0, VK_SUBPASS_EXTERNAL, attachmentStages, VK_PIPELINE_STAGE_TRANSFER_BIT, attachmentAccess,
                           VK_ACCESS_TRANSFER_READ_BIT, 0};
        VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
        info.attachmentCount = 2;
        info.pAttachments = attachments;
        info.subpassCount = 1;
        info.pSubpasses = &subpass;
        info.dependencyCount = 2;
        info.pDependencies = dependencies;
        VkRenderPass made;
        PPOM_VK_CHECK(vkCreateRenderPass(context_.device(), &info, nullptr, &made));
        return made;
    }

    VkShaderModule shaderModule(const std::string& name)
    {
        auto it = modules_.find(name);
        if (it != modules_.end()) return it->second;
        auto found = embeddedSpirvModules().find(name);
        if (found == embeddedSpirvModules().end()) throw Failure{"SPIR-V module " + name + " is not in the build"};
        VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
        info.codeSize = found->second.size() * 4;
        info.pCode = found->second.data();
        VkShaderModule module;
        PPOM_VK_CHECK(vkCreateShaderModule(context_.device(), &info, nullptr, &module));
        return modules_[name] = module;
    }

    // The pass's fixed-function state: triangle lists without vertex input, depth test LESS with
    // writes, the plan's culling (counter-clockwise front faces; the viewport's flipped y keeps
    // OpenGL's winding and image orientation), blending and colour writes.
    VkPipeline pipeline(const Pass& pass, ShaderLanguage language)
    {
        std::string prefix = language == ShaderLanguage::Hlsl ? "hlsl/" : "glsl/";
        std::string key = prefix + variantFileName(pass.variant, "prog") + "|" + std::to_string(int(pass.cull)) + "|" +
                          std::to_string(int(pass.blend)) + (pass.colorWrites ? "" : "|no colour") + "|depth " +
                          std::to_string(int(pass.depthTest)) + (pass.depthWrites ? "w" : "") + std::to_string(pass.depthBias);
        auto it = pipelines_.find(key);
        if (it != pipelines_.end()) return it->second;
        VkPipelineShaderStageCreateInfo stages[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
                                                     {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
        stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
        stages[0].module = shaderModule(prefix + variantFileName(pass.variant, "vert"));
        stages[0].pName = "main";
        stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
        stages[1].module = shaderModule(prefix + variantFileName(pass.variant, "frag"));
        stages[1].pName = "main";
        VkPipelineVertexInputStateCreateInfo vertexInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
        VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
        assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
        VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
        viewport.viewportCount = 1;
        viewport.scissorCount = 1;
        VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
        raster.polygonMode = VK_POLYGON_MODE_FILL;
        raster.cullMode = pass.cull == CullMode::None ? VK_CULL_MODE_NONE : pass.cull == CullMode::Front ? VK_CULL_MODE_FRONT_BIT : VK_CULL_MODE_BACK_BIT;
        raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
        raster.lineWidth = 1.0f;
        raster.depthBiasEnable = pass.depthBias != 0.0f ? VK_TRUE : VK_FALSE;
        raster.depthBiasConstantFactor = pass.depthBias;
        VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
        multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
        VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
        depth.depthTestEnable = VK_TRUE;
        depth.depthWriteEnable = pass.depthWrites ? VK_TRUE : VK_FALSE;
        depth.depthCompareOp = pass.depthTest == DepthTest::Less        ? VK_COMPARE_OP_LESS
                               : pass.depthTest == DepthTest::LessEqual ? VK_COMPARE_OP_LESS_OR_EQUAL
                                                                        : VK_COMPARE_OP_ALWAYS;
        VkPipelineColorBlendAttachmentState blend{};
        blend.colorWriteMask = pass.colorWrites ? VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT : 0;
        if (pass.blend == BlendMode::Over) {
            blend.blendEnable = VK_TRUE;
            blend.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
            blend.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
            blend.colorBlendOp = VK_BLEND_OP_ADD;
            blend.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
            blend.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
            blend.alphaBlendOp = VK_BLEND_OP_ADD;
        }
        VkPipelineColorBlendStateCreateInfo colorBlend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
        colorBlend.attachmentCount = 1;
        colorBlend.pAttachments = &blend;
        VkDynamicState dynamic[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
        VkPipelineDynamicStateCreateInfo dynamicState{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
        dynamicState.dynamicStateCount = 2;
        dynamicState.pDynamicStates = dynamic;
        VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
        info.stageCount = 2;
        info.pStages = stages;
        info.pVertexInputState = &vertexInput;
        info.pInputAssemblyState = &assembly;
        info.pViewportState = &viewport;
        info.pRasterizationState = &raster;
        info.pMultisampleState = &multisample;
        info.pDepthStencilState = &depth;
        info.pColorBlendState = &colorBlend;
        info.pDynamicState = &dynamicState;
        info.layout = pipelineLayout_;
        info.renderPass = clearPass_;
        VkPipeline made;
        PPOM_VK_CHECK(vkCreateGraphicsPipelines(context_.device(), VK_NULL_HANDLE, 1, &info, nullptr, &made));
        return pipelines_[key] = made;
    }

    // ---- uploads ----

    VkSampler sampler(const SamplerState& s, uint32_t levels)
    {
        std::string key = std::to_string(int(s.magFilter)) + std::to_string(int(s.minFilter)) + std::to_string(int(s.mipFilter)) +
                          std::to_string(int(s.wrapS)) + std::to_string(int(s.wrapT)) + "|" + std::to_string(levels);
        auto it = samplers_.find(key);
        if (it != samplers_.end()) return it->second;
        VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
        info.magFilter = s.magFilter == Filter::Linear ? VK_FILTER_LINEAR : VK_FILTER_NEAREST;
        info.minFilter = s.minFilter == Filter::Linear ? VK_FILTER_LINEAR : VK_FILTER_NEAREST;
        info.mipmapMode = s.mipFilter == MipFilter::Linear ? VK_SAMPLER_MIPMAP_MODE_LINEAR : VK_SAMPLER_MIPMAP_MODE_NEAREST;
        info.addressModeU = addressMode(s.wrapS);
        info.addressModeV = addressMode(s.wrapT);
        info.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
        info.minLod = 0.0f;
        // No mip filter: level 0 only, as OpenGL's GL_LINEAR / GL_NEAREST minification.
        info.maxLod = s.mipFilter == MipFilter::None ? 0.0f : float(levels - 1);
        VkSampler made;
        PPOM_VK_CHECK(vkCreateSampler(context_.device(), &info, nullptr, &made));
        return samplers_[key] = made;
    }

    // An image with `levels` levels from `bytes` (each level's texels in turn), or, with
    // generateMips, level 0 from `bytes` and the rest by linear blits (2x2 box averages, in linear
    // space for sRGB formats).
    vk::Image uploadImage(uint32_t width, uint32_t height, uint32_t levels, VkFormat format, uint32_t texelBytes,
                      const std::vector<const void*>& levelData, bool generateMips)
    {
        vk::Image im = context_.createImage(width, height, levels, format,
                                        VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                        VK_IMAGE_ASPECT_COLOR_BIT);
        std::vector<VkBufferImageCopy> copies;
        VkDeviceSize total = 0;
        for (uint32_t k = 0; k < levelData.size(); ++k) {
            uint32_t w = std::max(1u, width >> k), h = std::max(1u, height >> k);
            VkBufferImageCopy c{};
            c.bufferOffset = total;
            c.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, k, 0, 1};
            c.imageExtent = {w, h, 1};
            copies.push_back(c);
            total += VkDeviceSize(w) * h * texelBytes;
            total = (total + 3) & ~VkDeviceSize(3);  // offsets stay 4-byte aligned
        }
        Buffer staging = context_.createBuffer(total, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
        for (size_t k = 0; k < levelData.size(); ++k)
            std::memcpy(static_cast<uint8_t*>(staging.mapped) + copies[k].bufferOffset, levelData[k],
                        size_t(copies[k].imageExtent.width) * copies[k].imageExtent.height * texelBytes);
        context_.submitAndWait([&](VkCommandBuffer cmd) {
            imageBarrier(cmd, im.image, VK_IMAGE_ASPECT_COLOR_BIT, 0, levels, VK_IMAGE_LAYOUT_UNDEFINED,
                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_TRANSFER_BIT,
                         VK_ACCESS_TRANSFER_WRITE_BIT);
            vkCmdCopyBufferToImage(cmd, staging.buffer, im.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, uint32_t(copies.size()),
                                   copies.data());
            if (generateMips) blitMipChain(cmd, im);
            imageBarrier(cmd, im.image, VK_IMAGE_ASPECT_COLOR_BIT, 0, levels, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                         VK_PIPELINE_STAGE_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT);
        });
        context_.destroy(staging);
        return im;
    }

    // Level k from level k - 1, each in TRANSFER_DST until the end (the source level is moved to
    // TRANSFER_SRC for its blit and back).
    static void blitMipChain(VkCommandBuffer cmd, const vk::Image& im)
    {
        for (uint32_t k = 1; k < im.levels; ++k) {
            imageBarrier(cmd, im.image, VK_IMAGE_ASPECT_COLOR_BIT, k - 1, 1, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                         VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT);
            VkImageBlit blit{};
            blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, k - 1, 0, 1};
            blit.srcOffsets[1] = {int32_t(std::max(1u, im.width >> (k - 1))), int32_t(std::max(1u, im.height >> (k - 1))), 1};
            blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, k, 0, 1};
            blit.dstOffsets[1] = {int32_t(std::max(1u, im.width >> k)), int32_t(std::max(1u, im.height >> k)), 1};
            vkCmdBlitImage(cmd, im.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, im.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit,
                           VK_FILTER_LINEAR);
            imageBarrier(cmd, im.image, VK_IMAGE_ASPECT_COLOR_BIT, k - 1, 1, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT,
                         VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
        }
    }

    void uploadScene()
    {
        for (size_t k = 0; k < scene_.heightMaps.size(); ++k) {
            const HeightMap& map = scene_.heightMaps[k];
            std::vector<const void*> levels;
            for (const HeightLevel& l : map.levels) levels.push_back(l.texels.data());
            Texture2D t;
            t.image = uploadImage(map.levels[0].width, map.levels[0].height, uint32_t(levels.size()), VK_FORMAT_R16_UNORM, 2, levels, false);
            t.sampler = sampler(resources_.heightMapSamplers[k], t.image.levels);
            heightMaps_.push_back(t);
            maxMips_.push_back(context_.createBuffer(resources_.maxMip[k].size() * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, resources_.maxMip[k].data()));
        }
        static const uint16_t zero = 0;
        static const uint8_t white[4] = {255, 255, 255, 255};
        flatMap_.image = uploadImage(1, 1, 1, VK_FORMAT_R16_UNORM, 2, {&zero}, false);
        flatMap_.sampler = sampler(SamplerState{}, 1);
        flatMaxMip_ = context_.createBuffer(resources_.flatMaxMip.size() * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, resources_.flatMaxMip.data());
        whiteMap_.image = uploadImage(1, 1, 1, VK_FORMAT_R8G8B8A8_UNORM, 4, {white}, false);
        whiteMap_.sampler = flatMap_.sampler;
        for (const MaterialTexture& m : resources_.textures) {
            const ppom::Image& image = scene_.images[size_t(m.image)];
            uint32_t levels = 1;
            for (uint32_t size = std::max(image.width, image.height); size > 1; size /= 2) ++levels;
            Texture2D t;
            t.image = uploadImage(image.width, image.height, levels, m.srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM, 4,
                                  {image.rgba.data()}, true);
            t.sampler = sampler(m.sampler, levels);
            materialMaps_.push_back(t);
        }
        counters_ = context_.createBuffer(PPOM_COUNTER_SLOTS * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
        createPrimitiveSets();
    }

    void createPrimitiveSets()
    {
        uint32_t count = uint32_t(std::max<size_t>(1, resources_.primitives.size()));
        VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, count},
                                        {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, count * 9},
                                        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, count * PPOM_MATERIAL_SLOTS}};
        VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
        info.maxSets = count;
        info.poolSizeCount = 3;
        info.pPoolSizes = sizes;
        PPOM_VK_CHECK(vkCreateDescriptorPool(context_.device(), &info, nullptr, &primitivePool_));
        for (const PrimitiveResources& p : resources_.primitives) {
            GpuPrimitive g;
            for (int b = 0; b < kPrimitiveBufferCount; ++b)
                g.buffers[b] = context_.createBuffer(p.buffers[b].size, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, p.buffers[b].data);
            g.materialBlock = context_.createBuffer(sizeof p.materialBlock, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, &p.materialBlock);
            g.hullIndices = context_.createBuffer(p.lists.hullIndices.size() * 4, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, p.lists.hullIndices.data());
            g.primitiveSet = allocateSet(primitivePool_, PPOM_SET_PRIMITIVE);
            DescriptorWrites w(g.primitiveSet);
            const int bindings[] = {PPOM_BINDING_POSITIONS, PPOM_BINDING_EXTRUSION, PPOM_BINDING_UVS,       PPOM_BINDING_INDICES,
                                    PPOM_BINDING_PRISMS,    PPOM_BINDING_BOUNDS,    PPOM_BINDING_DIAGONALS, PPOM_BINDING_NEIGHBORS,
                                    PPOM_BINDING_MATERIAL_STREAMS};
            for (int b = 0; b < int(PrimitiveBuffer::AllTriangles); ++b) w.buffer(bindings[b], VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, g.buffers[b]);
            w.buffer(PPOM_BINDING_MATERIAL, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, g.materialBlock);
            const int maps[PPOM_MATERIAL_SLOTS] = {PPOM_BINDING_BASE_COLOR_MAP, PPOM_BINDING_METALLIC_ROUGHNESS_MAP, PPOM_BINDING_NORMAL_MAP,
                                                   PPOM_BINDING_OCCLUSION_MAP, PPOM_BINDING_EMISSIVE_MAP};
            for (int k = 0; k < PPOM_MATERIAL_SLOTS; ++k) w.texture(maps[k], p.maps[k] >= 0 ? materialMaps_[size_t(p.maps[k])] : whiteMap_);
            w.apply(context_.device());
            primitives_.push_back(g);
        }
    }

    // ---- descriptors ----

    VkDescriptorSet allocateSet(VkDescriptorPool pool, int set)
    {
        VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        info.descriptorPool = pool;
        info.descriptorSetCount = 1;
        info.pSetLayouts = &setLayouts_[size_t(set)];
        VkDescriptorSet out;
        PPOM_VK_CHECK(vkAllocateDescriptorSets(context_.device(), &info, &out));
        return out;
    }

    // The writes of one descriptor set, applied together (the infos must stay put until then).
    class DescriptorWrites {
    public:
        explicit DescriptorWrites(VkDescriptorSet set) : set_(set) {}
        void buffer(int binding, VkDescriptorType type, const Buffer& b, VkDeviceSize offset = 0, VkDeviceSize range = VK_WHOLE_SIZE)
        {
            buffers_.push_back({b.buffer, offset, range});
            writes_.push_back({binding, type, buffers_.size() - 1, false});
        }
        void texture(int binding, const Texture2D& t)
        {
            images_.push_back({t.sampler, t.image.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
            writes_.push_back({binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, images_.size() - 1, true});
        }
        void apply(VkDevice device) const
        {
            std::vector<VkWriteDescriptorSet> out;
            for (const Write& w : writes_) {
                VkWriteDescriptorSet d{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
                d.dstSet = set_;
                d.dstBinding = uint32_t(w.binding);
                d.descriptorCount = 1;
                d.descriptorType = w.type;
                if (w.image) d.pImageInfo = &images_[w.index];
                else d.pBufferInfo = &buffers_[w.index];
                out.push_back(d);
            }
            vkUpdateDescriptorSets(device, uint32_t(out.size()), out.data(), 0, nullptr);
        }

    private:
        struct Write {
            int binding;
            VkDescriptorType type;
            size_t index;
            bool image;
        };
        VkDescriptorSet set_;
        std::vector<VkDescriptorBufferInfo> buffers_;
        std::vector<VkDescriptorImageInfo> images_;
        std::vector<Write> writes_;
    };

    // ---- frames ----

    void ensureTarget(uint32_t width, uint32_t height)
    {
        if (width == width_ && height == height_) return;
        destroyTarget();
        width_ = width;
        height_ = height;
        color_ = context_.createImage(width, height, 1, kColorFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                      VK_IMAGE_ASPECT_COLOR_BIT);
        depth_ = context_.createImage(width, height, 1, kDepthFormat,
                                      VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, VK_IMAGE_ASPECT_DEPTH_BIT);
        VkImageView views[2] = {color_.view, depth_.view};
        VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
        info.renderPass = clearPass_;
        info.attachmentCount = 2;
        info.pAttachments = views;
        info.width = width;
        info.height = height;
        info.layers = 1;
        PPOM_VK_CHECK(vkCreateFramebuffer(context_.device(), &info, nullptr, &framebuffer_));
        colorReadback_ = context_.createBuffer(VkDeviceSize(width) * height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
        depthReadback_ = context_.createBuffer(VkDeviceSize(width) * height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    }

    // Hidden-fragment culling's two depth copies at the target's size, made by the first frame that
    // culls (ppomCullKeeps reads them texel by texel), each left in the layout its descriptors name.
    void ensureCullDepth()
    {
        if (nearestHullDepth_.image.image) return;
        context_.requireFormat(kDepthFormat, VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT,
                               "hidden-fragment culling's depth copies (sampled 32-bit float depth)");
        createCullDepth(nearestHullDepth_);
        createCullDepth(firstPassDepth_);
        hitDepth_ = context_.createBuffer(VkDeviceSize(width_) * height_ * 8, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    }

    void createCullDepth(Texture2D& t)
    {
        t.image = context_.createImage(width_, height_, 1, kDepthFormat, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                       VK_IMAGE_ASPECT_DEPTH_BIT);
        SamplerState nearest;
        nearest.magFilter = nearest.minFilter = Filter::Nearest;
        nearest.mipFilter = MipFilter::None;
        nearest.wrapS = nearest.wrapT = Wrap::Clamp;
        t.sampler = sampler(nearest, 1);
        context_.submitAndWait([&](VkCommandBuffer cmd) {
            imageBarrier(cmd, t.image.image, VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                         VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT);
        });
    }

    void destroyTarget()
    {
        if (framebuffer_) vkDestroyFramebuffer(context_.device(), framebuffer_, nullptr);
        framebuffer_ = VK_NULL_HANDLE;
        context_.destroy(color_);
        context_.destroy(depth_);
        context_.destroy(nearestHullDepth_.image);
        context_.destroy(firstPassDepth_.image);
        context_.destroy(hitDepth_);
        context_.destroy(colorReadback_);
        context_.destroy(depthReadback_);
        width_ = height_ = 0;
    }

    VkDeviceSize frameBlockStride() const
    {
        VkDeviceSize align = std::max<VkDeviceSize>(16, context_.properties().limits.minUniformBufferOffsetAlignment);
        return (sizeof(core::PpomFrame) + align - 1) / align * align;
    }

    // Every draw's frame block at its own aligned offset of one buffer (set 0 points each pass at
    // its draw's).
    void writeFrameBlocks(const FramePlan& plan)
    {
        VkDeviceSize need = std::max<size_t>(1, plan.draws.size()) * frameBlockStride();
        if (frameBlocks_.size < need) {
            context_.destroy(frameBlocks_);
            frameBlocks_ = context_.createBuffer(need, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
        }
        for (size_t i = 0; i < plan.draws.size(); ++i)
            std::memcpy(static_cast<uint8_t*>(frameBlocks_.mapped) + i * frameBlockStride(), &plan.draws[i].frame, sizeof(core::PpomFrame));
    }

    // A fresh pool each frame, sized for one set 0 per pass.
    void resetFramePool(uint32_t passes)
    {
        if (framePool_ && passes <= framePoolCapacity_) {
            PPOM_VK_CHECK(vkResetDescriptorPool(context_.device(), framePool_, 0));
            return;
        }
        if (framePool_) vkDestroyDescriptorPool(context_.device(), framePool_, nullptr);
        framePoolCapacity_ = std::max(passes, 2 * framePoolCapacity_);
        VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, framePoolCapacity_},
                                        {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, framePoolCapacity_ * 4},
                                        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, framePoolCapacity_ * 3}};
        VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
        info.maxSets = framePoolCapacity_;
        info.poolSizeCount = 3;
        info.pPoolSizes = sizes;
        PPOM_VK_CHECK(vkCreateDescriptorPool(context_.device(), &info, nullptr, &framePool_));
    }

    // Set 0 of one pass; `culling`: the frame culls hidden fragments (FramePlan::cullHiddenFragments).
    VkDescriptorSet drawSet(size_t drawIndex, const Draw& draw, const Pass& pass, bool culling)
    {
        VkDescriptorSet set = allocateSet(framePool_, PPOM_SET_DRAW);
        DescriptorWrites w(set);
        bool relief = draw.heightMap >= 0;
        w.buffer(PPOM_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, frameBlocks_, drawIndex * frameBlockStride(), sizeof(core::PpomFrame));
        w.texture(PPOM_BINDING_HEIGHT_MAP, relief ? heightMaps_[size_t(draw.heightMap)] : flatMap_);
        w.buffer(PPOM_BINDING_MAX_MIP, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, relief ? maxMips_[size_t(draw.heightMap)] : flatMaxMip_);
        w.buffer(PPOM_BINDING_COUNTERS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, counters_);
        PrimitiveBuffer list = pass.triangles == TriangleList::Flat ? PrimitiveBuffer::FlatTriangles : PrimitiveBuffer::AllTriangles;
        w.buffer(PPOM_BINDING_TRIANGLE_LIST, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, primitives_[draw.primitive].buffers[int(list)]);
        // Hidden-fragment culling's depth copies, once the phase before has made them (the culling
        // variants read them); before that and in frames without culling, every binding of the
        // layout still holds a valid descriptor.
        w.texture(PPOM_BINDING_NEAREST_HULL_DEPTH, culling && pass.phase != Phase::HullDepth ? nearestHullDepth_ : flatMap_);
        bool afterMain = pass.phase > Phase::Main;
        w.texture(PPOM_BINDING_FIRST_PASS_DEPTH, culling && afterMain ? firstPassDepth_ : flatMap_);
        w.buffer(PPOM_BINDING_HIT_DEPTH, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, culling ? hitDepth_ : counters_);
        w.apply(context_.device());
        return set;
    }

    // The frame: one render pass over every phase; with hidden-fragment culling (render_plan.h
    // Phase), the hit-depth buffer filled first and one render pass a phase or two (colour and
    // depth kept after the first, which clears them). Between them: after the hulls' depth, its copy
    // into nearestHullDepth_; after Main, into firstPassDepth_; after the phases that write the
    // hit-depth buffer and those that read it, a barrier for the fragment stage.
    void recordFrame(VkCommandBuffer cmd, const FramePlan& plan, ShaderLanguage language)
    {
        uint32_t passes = 0;
        for (const Draw& d : plan.draws) passes += uint32_t(d.passes.size());
        resetFramePool(std::max(1u, passes));
        if (!plan.cullHiddenFragments) {
            recordPhases(cmd, clearPass_, plan, {Phase::Main, Phase::Blend}, language);
        } else {
            const VkDeviceSize half = VkDeviceSize(width_) * height_ * 4;
            vkCmdFillBuffer(cmd, hitDepth_.buffer, 0, half, 0x3F800000u);  // 1.0f
            vkCmdFillBuffer(cmd, hitDepth_.buffer, half, half, 0u);        // no hull fragments
            recordStageBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
            recordPhases(cmd, clearPass_, plan, {Phase::HullDepth}, language);
            recordDepthCopy(cmd, nearestHullDepth_);
            recordPhases(cmd, keepAllPass_, plan, {Phase::Nearest}, language);
            recordStageBarrier(cmd, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT);
            recordPhases(cmd, keepAllPass_, plan, {Phase::ResolveNearest, Phase::Main}, language);
            recordDepthCopy(cmd, firstPassDepth_);
            recordPhases(cmd, keepAllPass_, plan, {Phase::LimitBehind, Phase::Behind}, language);
            recordStageBarrier(cmd, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT);
            recordPhases(cmd, keepAllPass_, plan, {Phase::ResolveWinners}, language);
            recordStageBarrier(cmd, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT);
            recordPhases(cmd, keepAllPass_, plan, {Phase::BehindShade}, language);
            recordStageBarrier(cmd, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT);
            recordPhases(cmd, keepAllPass_, plan, {Phase::ResolveFinal, Phase::Blend}, language);
        }
        recordReadback(cmd);
    }

    // What the commands before did at `stage` (the render pass's attachments too), made visible
    // to the fragment stage's buffer reads and writes and to the next render pass's attachments
    // (which it takes from TRANSFER_SRC, as the depth copies leave them).
    void recordStageBarrier(VkCommandBuffer cmd, VkPipelineStageFlags stage, VkAccessFlags access)
    {
        const VkPipelineStageFlags attachmentStages =
            VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
        VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
        barrier.srcAccessMask = access | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
        barrier.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_READ_BIT;
        vkCmdPipelineBarrier(cmd, stage | attachmentStages, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1,
                             &barrier, 0, nullptr, 0, nullptr);
    }

    // One render pass drawing `phases` in order, each over all draws (the plan's order).
    void recordPhases(VkCommandBuffer cmd, VkRenderPass renderPass, const FramePlan& plan, std::initializer_list<Phase> phases,
                      ShaderLanguage language)
    {
        VkClearValue clears[2] = {};
        clears[1].depthStencil = {1.0f, 0};
        VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
        begin.renderPass = renderPass;
        begin.framebuffer = framebuffer_;
        begin.renderArea = {{0, 0}, {width_, height_}};
        begin.clearValueCount = 2;
        begin.pClearValues = clears;
        vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
        // y flipped: clip y = +1 at the top row, as OpenGL shows it; rows come back top to bottom.
        VkViewport viewport{0.0f, float(height_), float(width_), -float(height_), 0.0f, 1.0f};
        VkRect2D scissor{{0, 0}, {width_, height_}};
        vkCmdSetViewport(cmd, 0, 1, &viewport);
        vkCmdSetScissor(cmd, 0, 1, &scissor);
        for (Phase phase : phases)
            for (size_t i = 0; i < plan.draws.size(); ++i) {
                const Draw& draw = plan.draws[i];
                for (const Pass& pass : draw.passes) {
                    if (pass.phase != phase) continue;
                    VkDescriptorSet sets[2] = {drawSet(i, draw, pass, plan.cullHiddenFragments), primitives_[draw.primitive].primitiveSet};
                    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline(pass, language));
                    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_, 0, 2, sets, 0, nullptr);
                    if (pass.hullIndexed) {
                        vkCmdBindIndexBuffer(cmd, primitives_[draw.primitive].hullIndices.buffer, 0, VK_INDEX_TYPE_UINT32);
                        vkCmdDrawIndexed(cmd, pass.vertexCount, 1, 0, 0, 0);
                    } else {
                        vkCmdDraw(cmd, pass.vertexCount, 1, 0, 0);
                    }
                }
            }
        vkCmdEndRenderPass(cmd);
    }

    // The depth buffer (left in TRANSFER_SRC by the render pass) into `to`, for the fragment
    // shaders of the passes after it.
    void recordDepthCopy(VkCommandBuffer cmd, const Texture2D& to)
    {
        imageBarrier(cmd, to.image.image, VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT,
                     VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
        VkImageCopy copy{};
        copy.srcSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};
        copy.dstSubresource = copy.srcSubresource;
        copy.extent = {width_, height_, 1};
        vkCmdCopyImage(cmd, depth_.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, to.image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                       &copy);
        imageBarrier(cmd, to.image.image, VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT);
    }

    void recordReadback(VkCommandBuffer cmd)
    {
        VkBufferImageCopy copy{};
        copy.imageExtent = {width_, height_, 1};
        copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        vkCmdCopyImageToBuffer(cmd, color_.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, colorReadback_.buffer, 1, &copy);
        copy.imageSubresource.aspectMask = VK_IMAGE_ASPECT_DEPTH_BIT;
        vkCmdCopyImageToBuffer(cmd, depth_.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, depthReadback_.buffer, 1, &copy);
        // The copies and the fragment stage's counter atomics, made visible to the host's reads.
        VkMemoryBarrier toHost{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
        toHost.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT | VK_ACCESS_SHADER_WRITE_BIT;
        toHost.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
        vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1,
                             &toHost, 0, nullptr, 0, nullptr);
    }

    const CookedScene& scene_;
    SceneResources resources_;
    Context context_;
    bool validation_;
    std::vector<VkDescriptorSetLayout> setLayouts_;
    VkPipelineLayout pipelineLayout_ = VK_NULL_HANDLE;
    VkRenderPass clearPass_ = VK_NULL_HANDLE, keepAllPass_ = VK_NULL_HANDLE;
    std::map<std::string, VkShaderModule> modules_;
    std::map<std::string, VkPipeline> pipelines_;
    std::map<std::string, VkSampler> samplers_;
    std::vector<Texture2D> heightMaps_, materialMaps_;
    Texture2D flatMap_, whiteMap_;
    std::vector<Buffer> maxMips_;
    Buffer flatMaxMip_, frameBlocks_, counters_;
    std::vector<GpuPrimitive> primitives_;
    VkDescriptorPool primitivePool_ = VK_NULL_HANDLE, framePool_ = VK_NULL_HANDLE;
    uint32_t framePoolCapacity_ = 0;
    vk::Image color_, depth_;
    Texture2D nearestHullDepth_, firstPassDepth_;  // hidden-fragment culling's depth copies
    Buffer hitDepth_;                              // and its hit-depth buffer
    Buffer colorReadback_, depthReadback_;
    VkFramebuffer framebuffer_ = VK_NULL_HANDLE;
    uint32_t width_ = 0, height_ = 0;
};

}  // namespace

std::unique_ptr<VkRenderer> VkRenderer::create(const CookedScene& scene, const VkRendererOptions& options, std::string& error)
{
    try {
        auto renderer = std::make_unique<VkRendererImpl>(scene, options);
        if (!renderer->validationMessages().empty()) {
            error = "Vulkan: " + renderer->validationMessages().front();
            return nullptr;
        }
        return renderer;
    } catch (const vk::Failure& f) {
        error = "Vulkan: " + f.message;
        return nullptr;
    }
}

}  // namespace ppom
