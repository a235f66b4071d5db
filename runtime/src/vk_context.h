// vk_context.h - the Vulkan objects under the backend: instance (with the validation layer when
// asked), device, queue, one-shot command submission, and buffers and images with their memory.
// Nothing ppom-specific: vk_renderer.cpp puts the draw plan on top.
#pragma once

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "vk_loader.h"

namespace ppom::vk {

// A Vulkan call that failed, or a missing capability; thrown inside the backend, caught at its
// interface and turned into its `error` string.
struct Failure {
    std::string message;
};

void check(VkResult result, const char* call);
#define PPOM_VK_CHECK(call) ::ppom::vk::check((call), #call)

// A buffer in host-visible, coherent memory, mapped for its whole life. (Every memory of
// lavapipe and integrated GPUs is host-visible; a discrete GPU reads it over the bus, which is
// what a reference backend can afford: engines keep their own allocators.)
struct Buffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    void* mapped = nullptr;
    VkDeviceSize size = 0;
};

struct Image {
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    uint32_t width = 0, height = 0, levels = 1;
};

class Context {
public:
    // Throws Failure naming what is missing.
    explicit Context(bool validation);
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    const VkPhysicalDeviceProperties& properties() const { return properties_; }
    std::string deviceName() const { return properties_.deviceName; }
    const std::vector<std::string>& validationMessages() const { return messages_; }
    size_t validationMessageCount() const;

    // Size 0 makes a 16-byte buffer: Vulkan has no empty buffers, and every binding must be valid.
    Buffer createBuffer(VkDeviceSize size, VkBufferUsageFlags usage, const void* data = nullptr);
    void destroy(Buffer& buffer);
    Image createImage(uint32_t width, uint32_t height, uint32_t levels, VkFormat format, VkImageUsageFlags usage,
                      VkImageAspectFlags aspect);
    void destroy(Image& image);
    void requireFormat(VkFormat format, VkFormatFeatureFlags features, const char* what) const;

    // Records into a fresh command buffer, submits it and waits for it.
    template <typename Record>
    void submitAndWait(Record record)
    {
        VkCommandBuffer cmd = beginOneShot();
        record(cmd);
        endOneShot(cmd);
    }

private:
    void createInstance(bool validation);
    void pickDevice();
    void createDevice();
    uint32_t memoryType(uint32_t allowed, VkMemoryPropertyFlags wanted) const;
    VkCommandBuffer beginOneShot();
    void endOneShot(VkCommandBuffer cmd);
    static VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                    VkDebugUtilsMessageTypeFlagsEXT type,
                                                    const VkDebugUtilsMessengerCallbackDataEXT* data, void* self);

    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties_{};
    VkPhysicalDeviceMemoryProperties memory_{};
    uint32_t queueFamily_ = 0;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    VkCommandPool pool_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
    mutable std::mutex messagesMutex_;
    std::vector<std::string> messages_;
};

}  // namespace ppom::vk
