// vk_loader.cpp - see vk_loader.h.
#include "vk_loader.h"

#include <dlfcn.h>

namespace ppom::vk {

#define PPOM_VK_DEFINE(name) PFN_##name name = nullptr;
PPOM_VK_INSTANCE_FUNCTIONS(PPOM_VK_DEFINE)
PPOM_VK_DEVICE_FUNCTIONS(PPOM_VK_DEFINE)
#undef PPOM_VK_DEFINE

namespace {
PFN_vkGetInstanceProcAddr getInstanceProcAddr = nullptr;
}

bool loadGlobalFunctions(std::string& error)
{
    if (getInstanceProcAddr) return true;
    void* loader = dlopen("libvulkan.so.1", RTLD_NOW | RTLD_LOCAL);
    if (!loader) {
        error = "no Vulkan loader: libvulkan.so.1 cannot be opened (Debian: libvulkan1, and mesa-vulkan-drivers for lavapipe)";
        return false;
    }
    getInstanceProcAddr = reinterpret_cast<PFN_vkGetInstanceProcAddr>(dlsym(loader, "vkGetInstanceProcAddr"));
    if (!getInstanceProcAddr) {
        error = "the Vulkan loader libvulkan.so.1 has no vkGetInstanceProcAddr";
        return false;
    }
    vkCreateInstance = reinterpret_cast<PFN_vkCreateInstance>(getInstanceProcAddr(nullptr, "vkCreateInstance"));
    vkEnumerateInstanceLayerProperties = reinterpret_cast<PFN_vkEnumerateInstanceLayerProperties>(
        getInstanceProcAddr(nullptr, "vkEnumerateInstanceLayerProperties"));
    vkEnumerateInstanceExtensionProperties = reinterpret_cast<PFN_vkEnumerateInstanceExtensionProperties>(
        getInstanceProcAddr(nullptr, "vkEnumerateInstanceExtensionProperties"));
    return true;
}

void loadInstanceFunctions(VkInstance instance)
{
#define PPOM_VK_LOAD(name) \
    name = reinterpret_cast<PFN_##name>(getInstanceProcAddr(instance, #name));
    PPOM_VK_INSTANCE_FUNCTIONS(PPOM_VK_LOAD)
#undef PPOM_VK_LOAD
}

void loadDeviceFunctions(VkInstance instance)
{
    // The loader's trampolines (from vkGetInstanceProcAddr, not vkGetDeviceProcAddr) dispatch on
    // the handle they are given, so these process-wide pointers serve every device at once.
#define PPOM_VK_LOAD(name) \
    name = reinterpret_cast<PFN_##name>(getInstanceProcAddr(instance, #name));
    PPOM_VK_DEVICE_FUNCTIONS(PPOM_VK_LOAD)
#undef PPOM_VK_LOAD
}

}  // namespace ppom::vk
