// vk_context.cpp - see vk_context.h.
#include "vk_context.h"

#include <cstring>

namespace ppom::vk {

namespace {
const char* const kValidationLayer = "VK_LAYER_KHRONOS_validation";

const char* resultName(VkResult r)
{
    switch (r) {
    case VK_ERROR_OUT_OF_HOST_MEMORY: return "VK_ERROR_OUT_OF_HOST_MEMORY";
    case VK_ERROR_OUT_OF_DEVICE_MEMORY: return "VK_ERROR_OUT_OF_DEVICE_MEMORY";
    case VK_ERROR_INITIALIZATION_FAILED: return "VK_ERROR_INITIALIZATION_FAILED";
    case VK_ERROR_DEVICE_LOST: return "VK_ERROR_DEVICE_LOST";
    case VK_ERROR_LAYER_NOT_PRESENT: return "VK_ERROR_LAYER_NOT_PRESENT";
    case VK_ERROR_EXTENSION_NOT_PRESENT: return "VK_ERROR_EXTENSION_NOT_PRESENT";
    case VK_ERROR_FEATURE_NOT_PRESENT: return "VK_ERROR_FEATURE_NOT_PRESENT";
    case VK_ERROR_INCOMPATIBLE_DRIVER: return "VK_ERROR_INCOMPATIBLE_DRIVER";
    default: return "a Vulkan error";
    }
}

bool hasLayer(const char* name)
{
    uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vkEnumerateInstanceLayerProperties(&count, layers.data());
    for (const VkLayerProperties& l : layers)
        if (std::strcmp(l.layerName, name) == 0) return true;
    return false;
}

bool layerHasExtension(const char* layer, const char* extension)
{
    uint32_t count = 0;
    vkEnumerateInstanceExtensionProperties(layer, &count, nullptr);
    std::vector<VkExtensionProperties> extensions(count);
    vkEnumerateInstanceExtensionProperties(layer, &count, extensions.data());
    for (const VkExtensionProperties& e : extensions)
        if (std::strcmp(e.extensionName, extension) == 0) return true;
    return false;
}
}  // namespace

void check(VkResult result, const char* call)
{
    if (result != VK_SUCCESS) throw Failure{std::string(call) + " failed: " + resultName(result) + " (" + std::to_string(int(result)) + ")"};
}

Context::Context(bool validation)
{
    std::string error;
    if (!loadGlobalFunctions(error)) throw Failure{error};
    createInstance(validation);
    pickDevice();
    createDevice();
}

Context::~Context()
{
    if (device_) {
        vkDeviceWaitIdle(device_);
        vkDestroyFence(device_, fence_, nullptr);
        vkDestroyCommandPool(device_, pool_, nullptr);
        vkDestroyDevice(device_, nullptr);
    }
    if (messenger_) vkDestroyDebugUtilsMessengerEXT(instance_, messenger_, nullptr);
    if (instance_) vkDestroyInstance(instance_, nullptr);
}

size_t Context::validationMessageCount() const
{
    std::lock_guard<std::mutex> lock(messagesMutex_);
    return messages_.size();
}

VKAPI_ATTR VkBool32 VKAPI_CALL Context::onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                  VkDebugUtilsMessageTypeFlagsEXT, const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                  void* self)
{
    auto* context = static_cast<Context*>(self);
    std::lock_guard<std::mutex> lock(context->messagesMutex_);
    const char* level = severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? "error" : "warning";
    context->messages_.push_back(std::string("validation ") + level + ": " + (data && data->pMessage ? data->pMessage : "(no text)"));
    return VK_FALSE;
}

// Vulkan 1.2; with validation: the Khronos layer, its debug-utils messenger for warnings and
// errors, and synchronization validation where the layer offers VK_EXT_validation_features.
void Context::createInstance(bool validation)
{
    if (validation && !hasLayer(kValidationLayer))
        throw Failure{std::string("the Vulkan validation layer ") + kValidationLayer + " is not installed (Debian: vulkan-validationlayers)"};
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "ppom";
    app.apiVersion = VK_API_VERSION_1_2;
    std::vector<const char*> layers, extensions;
    VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = enables;
    VkDebugUtilsMessengerCreateInfoEXT messenger{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messenger.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messenger.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                            VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messenger.pfnUserCallback = onMessage;
    messenger.pUserData = this;
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    if (validation) {
        layers.push_back(kValidationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
        info.pNext = &messenger;  // messages from vkCreateInstance itself too
        if (layerHasExtension(kValidationLayer, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME)) {
            extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
            features.pNext = &messenger;  // the messenger's own chain stays empty: it is reused below
            info.pNext = &features;
        }
    }
    info.enabledLayerCount = uint32_t(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    VkResult created = vkCreateInstance(&info, nullptr, &instance_);
    if (created == VK_ERROR_INCOMPATIBLE_DRIVER)
        throw Failure{"no Vulkan 1.2 driver is installed (Debian: mesa-vulkan-drivers for lavapipe, or the GPU vendor's driver)"};
    PPOM_VK_CHECK(created);
    loadInstanceFunctions(instance_);
    loadDeviceFunctions(instance_);
    if (validation) PPOM_VK_CHECK(vkCreateDebugUtilsMessengerEXT(instance_, &messenger, nullptr, &messenger_));
}

// The first device of the best kind (discrete, integrated, virtual, CPU) that has Vulkan 1.2 and
// a graphics queue.
void Context::pickDevice()
{
    uint32_t count = 0;
    vkEnumeratePhysicalDevices(instance_, &count, nullptr);
    std::vector<VkPhysicalDevice> devices(count);
    vkEnumeratePhysicalDevices(instance_, &count, devices.data());
    auto rank = [](VkPhysicalDeviceType t) {
        return t == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU ? 0 : t == VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU ? 1 : t == VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU ? 2 : 3;
    };
    int best = 99;
    for (VkPhysicalDevice d : devices) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(d, &p);
        if (p.apiVersion < VK_API_VERSION_1_2) continue;
        uint32_t families = 0;
        vkGetPhysicalDeviceQueueFamilyProperties(d, &families, nullptr);
        std::vector<VkQueueFamilyProperties> props(families);
        vkGetPhysicalDeviceQueueFamilyProperties(d, &families, props.data());
        for (uint32_t f = 0; f < families; ++f)
            if ((props[f].queueFlags & VK_QUEUE_GRAPHICS_BIT) && rank(p.deviceType) < best) {
                best = rank(p.deviceType);
                physical_ = d;
                properties_ = p;
                queueFamily_ = f;
                break;
            }
    }
    if (!physical_)
        throw Failure{"no Vulkan 1.2 device with a graphics queue (" + std::to_string(count) +
                      " devices found; Debian: mesa-vulkan-drivers for lavapipe)"};
    vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);
}

// Fragment-stage atomics (the counters) and vertex-stage storage buffers with a writable
// declaration (GLSL declares every resource in every stage).
void Context::createDevice()
{
    VkPhysicalDeviceFeatures have;
    vkGetPhysicalDeviceFeatures(physical_, &have);
    if (!have.fragmentStoresAndAtomics) throw Failure{std::string(properties_.deviceName) + " lacks fragmentStoresAndAtomics (the shader counters)"};
    VkPhysicalDeviceFeatures features{};
    features.fragmentStoresAndAtomics = VK_TRUE;
    features.vertexPipelineStoresAndAtomics = have.vertexPipelineStoresAndAtomics;
    float priority = 1.0f;
    VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queue.queueFamilyIndex = queueFamily_;
    queue.queueCount = 1;
    queue.pQueuePriorities = &priority;
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queue;
    info.pEnabledFeatures = &features;
    PPOM_VK_CHECK(vkCreateDevice(physical_, &info, nullptr, &device_));
    vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);
    VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pool.queueFamilyIndex = queueFamily_;
    PPOM_VK_CHECK(vkCreateCommandPool(device_, &pool, nullptr, &pool_));
    VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    PPOM_VK_CHECK(vkCreateFence(device_, &fence, nullptr, &fence_));
}

uint32_t Context::memoryType(uint32_t allowed, VkMemoryPropertyFlags wanted) const
{
    for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
        if ((allowed & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & wanted) == wanted) return i;
    throw Failure{std::string(properties_.deviceName) + " has no memory type with the properties wanted"};
}

Buffer Context::createBuffer(VkDeviceSize size, VkBufferUsageFlags usage, const void* data)
{
    Buffer b;
    b.size = size ? size : 16;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = b.size;
    info.usage = usage;
    PPOM_VK_CHECK(vkCreateBuffer(device_, &info, nullptr, &b.buffer));
    VkMemoryRequirements need;
    vkGetBufferMemoryRequirements(device_, b.buffer, &need);
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = need.size;
    alloc.memoryTypeIndex = memoryType(need.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    PPOM_VK_CHECK(vkAllocateMemory(device_, &alloc, nullptr, &b.memory));
    PPOM_VK_CHECK(vkBindBufferMemory(device_, b.buffer, b.memory, 0));
    PPOM_VK_CHECK(vkMapMemory(device_, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped));
    if (data && size) std::memcpy(b.mapped, data, size_t(size));
    else std::memset(b.mapped, 0, size_t(b.size));
    return b;
}

void Context::destroy(Buffer& b)
{
    if (b.memory) vkFreeMemory(device_, b.memory, nullptr);  // unmapped with it
    if (b.buffer) vkDestroyBuffer(device_, b.buffer, nullptr);
    b = Buffer{};
}

Image Context::createImage(uint32_t width, uint32_t height, uint32_t levels, VkFormat format, VkImageUsageFlags usage,
                           VkImageAspectFlags aspect)
{
    Image im;
    im.width = width;
    im.height = height;
    im.levels = levels;
    im.format = format;
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {width, height, 1};
    info.mipLevels = levels;
    info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    PPOM_VK_CHECK(vkCreateImage(device_, &info, nullptr, &im.image));
    VkMemoryRequirements need;
    vkGetImageMemoryRequirements(device_, im.image, &need);
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = need.size;
    alloc.memoryTypeIndex = memoryType(need.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    PPOM_VK_CHECK(vkAllocateMemory(device_, &alloc, nullptr, &im.memory));
    PPOM_VK_CHECK(vkBindImageMemory(device_, im.image, im.memory, 0));
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = im.image;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = format;
    view.subresourceRange = {aspect, 0, levels, 0, 1};
    PPOM_VK_CHECK(vkCreateImageView(device_, &view, nullptr, &im.view));
    return im;
}

void Context::destroy(Image& im)
{
    if (im.view) vkDestroyImageView(device_, im.view, nullptr);
    if (im.image) vkDestroyImage(device_, im.image, nullptr);
    if (im.memory) vkFreeMemory(device_, im.memory, nullptr);
    im = Image{};
}

void Context::requireFormat(VkFormat format, VkFormatFeatureFlags features, const char* what) const
{
    VkFormatProperties p;
    vkGetPhysicalDeviceFormatProperties(physical_, format, &p);
    if ((p.optimalTilingFeatures & features) != features)
        throw Failure{std::string(properties_.deviceName) + " cannot use format " + std::to_string(int(format)) + " for " + what};
}

VkCommandBuffer Context::beginOneShot()
{
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = pool_;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    PPOM_VK_CHECK(vkAllocateCommandBuffers(device_, &alloc, &cmd));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    PPOM_VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
    return cmd;
}

void Context::endOneShot(VkCommandBuffer cmd)
{
    PPOM_VK_CHECK(vkEndCommandBuffer(cmd));
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd;
    PPOM_VK_CHECK(vkResetFences(device_, 1, &fence_));
    PPOM_VK_CHECK(vkQueueSubmit(queue_, 1, &submit, fence_));
    PPOM_VK_CHECK(vkWaitForFences(device_, 1, &fence_, VK_TRUE, UINT64_MAX));
    vkFreeCommandBuffers(device_, pool_, 1, &cmd);
}

}  // namespace ppom::vk
